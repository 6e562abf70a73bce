// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A long run through the attention controller that measures the memory it holds: resident set
// and Vulkan device memory after a warm-up and at the end. A run that keeps going for hours must
// not grow. scripts/soak runs 10,000 frames of each source on each backend; tests/test_soak.cpp a
// few hundred.
#include <cstdint>
#include <filesystem>
#include <string>

#include "saccade/pipeline.hpp"

namespace saccade::soak {

enum class Source {
    world,  // the simulated world's experiment 2, a new experiment (and controller) whenever one ends
    video,  // a video through a controller, looped; frame sizes alternate (see SoakOptions)
};

struct SoakOptions {
    Source source = Source::video;
    Backend backend = Backend::cpu;
    long frames = 10000;
    long warmup = 1000;          // frames before the start sample: every buffer has been made by then
    std::filesystem::path video;  // Source::video
    // Source::video: every this many frames the frame size changes between the video's own and
    // 640×480 (0: never), so that reallocation is soaked too.
    long resize_every = 500;
};

struct MemorySample {
    long frame = 0;
    std::uint64_t resident_bytes = 0, device_bytes = 0;
    // What malloc has handed out and not got back (glibc's mallinfo2): growing with the resident
    // set, a leak; constant while the resident set grows, fragmentation.
    std::uint64_t heap_bytes = 0;
};

struct SoakResult {
    MemorySample start, end;
    // (end − start) / start; 0 where start is 0 (no device memory on the CPU backend).
    double resident_growth() const;
    double device_growth() const;
};

std::uint64_t resident_bytes();  // this process's resident set, from /proc/self/statm
std::uint64_t heap_bytes();
SoakResult run(const SoakOptions& options);  // throws saccade::Error as the controller does
std::string describe(const SoakOptions& options, const SoakResult& result);  // one line

}  // namespace saccade::soak
