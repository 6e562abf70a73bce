// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// A 640×480 frame through the whole pipeline (saliency and surprise): the CPU backend with 1 and
// 2 threads, the Vulkan backend on its default device (SACCADE_VK_DEVICE picks another), upload
// and download included. Reports page faults per frame (the per-frame path must not allocate) and
// each pass's mean time.
#include <sys/resource.h>

#include <filesystem>
#include <map>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/saccade.hpp"
#include "sample_data.hpp"

namespace {

// Real frames: the first frames of vtest.avi scaled to 640×480.
std::vector<cv::Mat> sample_frames(int count) {
    const std::filesystem::path video_path = sample_file("vtest.avi");
    cv::VideoCapture video(video_path.string());
    if (!video.isOpened()) throw std::runtime_error("cannot open " + video_path.string() + ": run scripts/setup");
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    while (static_cast<int>(frames.size()) < count && video.read(frame)) {
        cv::Mat scaled;
        cv::resize(frame, scaled, {640, 480});
        frames.push_back(scaled);
    }
    return frames;
}

long minor_page_faults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

void run_frames(benchmark::State& state, saccade::Pipeline& pipeline) {
    static const std::vector<cv::Mat> frames = sample_frames(16);
    for (const cv::Mat& frame : frames) pipeline.process(frame);  // warm-up: buffers allocated once
    const long faults_before = minor_page_faults();
    std::size_t i = 0;
    std::map<std::string, double> pass_ms;  // Maps::pass_times (device time on Vulkan, wall time on the CPU), summed
    for (auto _ : state) {
        const saccade::Maps& maps = pipeline.process(frames[i++ % frames.size()]);
        benchmark::DoNotOptimize(maps.surprise.data);
        for (const saccade::PassTime& time : maps.pass_times) pass_ms[time.pass] += time.ms;
    }
    for (const auto& [pass, ms] : pass_ms) state.counters[pass + "_ms"] = ms / static_cast<double>(state.iterations());
    state.counters["page_faults_per_frame"] =
        benchmark::Counter(static_cast<double>(minor_page_faults() - faults_before) / state.iterations());
}

void BM_CpuFrame640x480(benchmark::State& state) {
    cv::setNumThreads(static_cast<int>(state.range(0)));
    saccade::Pipeline pipeline(saccade::Config{}, saccade::Backend::cpu);
    run_frames(state, pipeline);
}
BENCHMARK(BM_CpuFrame640x480)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VulkanFrame640x480(benchmark::State& state) {
    saccade::Pipeline pipeline(saccade::Config{}, saccade::Backend::vulkan);
    run_frames(state, pipeline);
}
BENCHMARK(BM_VulkanFrame640x480)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();

}  // namespace

BENCHMARK_MAIN();
