// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Each pass of the pass table alone, on each backend, on the first frame of vtest.avi scaled to
// 640×480, as the conformance tests run them (src/pass_runner.hpp).
//   BM_CpuPass/<pass>: the pass's CPU reference function on every input of the frame (each level,
//     θ or feature map), which are the Vulkan backend's planes; OpenCV's default threads, each call
//     alone (the CPU engine runs some passes side by side, which Maps::pass_times splits).
//   BM_VulkanPass/<pass>: the pass's device time from the timestamps, the whole frame submitted in
//     each iteration: the passes depend on one another, and a pass submitted alone would add the
//     submission's cost (about 0.15 ms on lavapipe) to each. 30 frames: lavapipe takes ~35 ms each.
#include <functional>
#include <iostream>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pass_runner.hpp"
#include "saccade/error.hpp"
#include "sample_data.hpp"

namespace {

cv::Mat sample_frame() {
    cv::VideoCapture video(sample_file("vtest.avi").string());
    cv::Mat frame, scaled;
    if (!video.read(frame)) throw saccade::Error("cannot read " + sample_file("vtest.avi").string() + ": run scripts/setup");
    cv::resize(frame, scaled, {640, 480}, 0, 0, cv::INTER_AREA);
    return scaled;
}

void cpu_pass(benchmark::State& state, saccade::PassRunner& runner, saccade::Pass pass) {
    runner.run_cpu(pass);  // the outputs' buffers, once
    for (auto _ : state) {
        runner.run_cpu(pass);
        benchmark::ClobberMemory();
    }
}

void vulkan_pass(benchmark::State& state, saccade::PassRunner& runner, saccade::Pass pass) {
    for (auto _ : state) state.SetIterationTime(runner.run_vulkan(pass) / 1e3);
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    try {
        saccade::PassRunner runner(saccade::Config{}, sample_frame());
        for (const saccade::Pass pass : saccade::itti_passes) {
            const std::string name(saccade::pass_name(pass));
            benchmark::RegisterBenchmark(("BM_CpuPass/" + name).c_str(), cpu_pass, std::ref(runner), pass)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            benchmark::RegisterBenchmark(("BM_VulkanPass/" + name).c_str(), vulkan_pass, std::ref(runner), pass)
                ->Unit(benchmark::kMillisecond)
                ->UseManualTime()
                ->Iterations(30);
        }
        benchmark::RunSpecifiedBenchmarks();
    } catch (const saccade::Error& error) {
        std::cerr << "saccade_bench_each_pass: " << error.what() << '\n';
        return 1;
    }
    benchmark::Shutdown();
    return 0;
}
