// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Milliseconds of one call, on the monotonic clock, and of a task on each of a run of frames.
#include <chrono>
#include <cstddef>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

namespace saccade::cli {

template <class F>
double time_ms(F&& work) {
    const auto start = std::chrono::steady_clock::now();
    std::forward<F>(work)();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// work(frame) on every frame; the first `warmup` run untimed (pipelines compile, caches fill).
template <class F>
std::vector<double> time_frames(const std::vector<cv::Mat>& frames, int warmup, F&& work) {
    std::vector<double> ms;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const double elapsed = time_ms([&] { work(frames[i]); });
        if (static_cast<int>(i) >= warmup) ms.push_back(elapsed);
    }
    return ms;
}

}  // namespace saccade::cli
