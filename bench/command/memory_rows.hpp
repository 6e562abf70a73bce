// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What one camera stream holds in memory: a video at 1920×1080 decoded and stepped through the
// pipeline and the attention controller, the process's resident memory (VmRSS) and its peak
// (VmHWM) meanwhile, and the stream's device memory.
#include <filesystem>
#include <string>

#include "saccade/pipeline.hpp"

namespace saccade::cli {

struct MemoryRow {
    std::string task;      // "stream through pipeline and controller"
    std::string backend;
    std::string size;      // "1920x1080"
    int frames = 0;
    double rss_mib = 0;        // the whole process's VmRSS after the frames
    double peak_rss_mib = 0;   // its VmHWM since the stream was made (the peak is reset first)
    double stream_rss_mib = 0; // VmRSS after the frames minus VmRSS before the stream was made
    double device_mib = 0;     // Pipeline::device_memory_bytes: the Vulkan arena; 0 on the CPU
};

// The stream runs in a child process forked for it, so that its figures are those of a program
// that runs one stream and nothing else, whatever ran before in the bench: call it before the
// bench has made threads (fork keeps only the calling one). Throws saccade::Error for an
// unreadable video or a backend that cannot run (the child's error), or a child that died.
MemoryRow memory_row(Backend backend, const std::filesystem::path& input, int frames);

}  // namespace saccade::cli
