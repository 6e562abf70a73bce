// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "soak/soak.hpp"

#include <malloc.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <memory>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/aruco_detector.hpp"
#include "saccade/devices.hpp"
#include "vulkan/memory_in_use.hpp"
#include "saccade/error.hpp"
#include "sim/experiment.hpp"

namespace saccade::soak {

namespace {

double growth(std::uint64_t start, std::uint64_t end) {
    return start == 0 ? 0.0 : (static_cast<double>(end) - static_cast<double>(start)) / static_cast<double>(start);
}

MemorySample sample(long frame) { return {frame, resident_bytes(), vulkan::memory_in_use(), heap_bytes()}; }

// Steps `frame_step(i)` for every frame, sampling after the warm-up and at the end.
SoakResult measure(const SoakOptions& options, const std::function<void(long)>& frame_step) {
    if (options.warmup < 0 || options.warmup >= options.frames)
        throw Error(fmt::format("soak: the warm-up ({}) must be shorter than the run ({} frames)", options.warmup, options.frames));
    SoakResult result;
    for (long i = 0; i < options.frames; ++i) {
        frame_step(i);
        if (i + 1 == options.warmup) result.start = sample(i + 1);
    }
    result.end = sample(options.frames);
    return result;
}

SoakResult soak_world(const SoakOptions& options) {
    std::unique_ptr<Experiment> experiment;
    unsigned seed = 1;
    return measure(options, [&](long) {
        if (!experiment) experiment = std::make_unique<Experiment>(ExperimentConfig{.seed = seed++, .backend = options.backend});
        if (!experiment->step()) experiment.reset();  // over: the next frame starts a new one
    });
}

SoakResult soak_video(const SoakOptions& options) {
    cv::VideoCapture video(options.video.string());
    if (!video.isOpened()) throw Error(options.video.string() + ": not a video that OpenCV can open");
    const auto marker = std::make_shared<ArucoDetector>(ArucoDetectorConfig{});
    AttentionController controller(HostConfig{}, {{"marker", marker, 0}}, Pipeline(Config{}, options.backend));
    cv::Mat frame, resized;
    return measure(options, [&](long i) {
        if (!video.read(frame)) {  // looped
            video.set(cv::CAP_PROP_POS_FRAMES, 0);
            if (!video.read(frame)) throw Error(options.video.string() + ": no frame can be decoded");
        }
        const bool other_size = options.resize_every > 0 && (i / options.resize_every) % 2 == 1;
        if (other_size) cv::resize(frame, resized, {640, 480});
        controller.step(other_size ? resized : frame);
    });
}

std::string mib(std::uint64_t bytes) { return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20)); }

}  // namespace

double SoakResult::resident_growth() const { return growth(start.resident_bytes, end.resident_bytes); }
double SoakResult::device_growth() const { return growth(start.device_bytes, end.device_bytes); }

std::uint64_t resident_bytes() {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t size = 0, resident = 0;
    if (!(statm >> size >> resident)) throw Error("/proc/self/statm cannot be read");
    return resident * static_cast<std::uint64_t>(sysconf(_SC_PAGE_SIZE));
}

std::uint64_t heap_bytes() {
    const struct mallinfo2 info = mallinfo2();
    return info.uordblks + info.hblkhd;
}

SoakResult run(const SoakOptions& options) {
    return options.source == Source::world ? soak_world(options) : soak_video(options);
}

std::string describe(const SoakOptions& options, const SoakResult& r) {
    return fmt::format("{} on {}: frames {}–{}: resident {} → {} ({:+.2f} %), device {} → {} ({:+.2f} %), heap {} → {}",
                       options.source == Source::world ? "world" : "video", to_string(options.backend), r.start.frame,
                       r.end.frame, mib(r.start.resident_bytes), mib(r.end.resident_bytes), 100 * r.resident_growth(),
                       mib(r.start.device_bytes), mib(r.end.device_bytes), 100 * r.device_growth(),
                       mib(r.start.heap_bytes), mib(r.end.heap_bytes));
}

}  // namespace saccade::soak
