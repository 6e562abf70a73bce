// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Checks that every backend's Pipeline must pass, shared by the CPU and Vulkan suites.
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

}  // namespace saccade::test
