// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Checks that every backend's Pipeline must pass, shared by the CPU and Vulkan suites, and by
// both models' pipelines.
#include <chrono>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "saccade/pipeline.hpp"

namespace saccade::test {

// A second look at the same frame is surprising only until reset() forgets the beliefs.
inline void expect_reset_forgets_the_beliefs(Pipeline& pipeline, const cv::Mat& frame) {
    pipeline.process(frame);
    EXPECT_GT(cv::countNonZero(pipeline.process(frame).surprise), 0);
    pipeline.reset();
    const Maps& maps = pipeline.process(frame);
    EXPECT_EQ(maps.frame_index, 0);
    EXPECT_EQ(cv::countNonZero(maps.surprise), 0);
}

// The passes' times, named in the pass table's order, are parts of the frame's: together no more
// than the whole call took. Twice: the second frame reuses the names written by the first.
// Returns the maps of the second frame.
template <class AnyPipeline>
const auto& expect_pass_times(AnyPipeline& pipeline, const cv::Mat& frame, const std::vector<std::string>& passes) {
    for (int i = 0;; ++i) {
        const auto start = std::chrono::steady_clock::now();
        const auto& maps = pipeline.process(frame);
        const double frame_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        std::vector<std::string> names;
        double sum = 0;
        for (const PassTime& t : maps.pass_times) {
            names.push_back(t.pass);
            EXPECT_GE(t.ms, 0.0) << t.pass;
            sum += t.ms;
        }
        EXPECT_EQ(names, passes);
        EXPECT_GT(sum, 0.0);
        EXPECT_LE(sum, frame_ms);
        if (i == 1) return maps;
    }
}

}  // namespace saccade::test
