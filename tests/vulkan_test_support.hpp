// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What every Vulkan test shares: the validation layer on (ctest sets SACCADE_VK_VALIDATION=1 too;
// this also covers running the binary by hand) and a check that it reported nothing; a missing
// device makes the test fail, never skip.
#include <cstdlib>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "vulkan/context.hpp"

namespace saccade::test {

class VulkanTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() { setenv("SACCADE_VK_VALIDATION", "1", 0); }
    void SetUp() override { messages_before_ = vulkan::validation_message_count(); }
    void TearDown() override {
        EXPECT_EQ(vulkan::validation_message_count(), messages_before_) << "the validation layer reported problems";
    }

private:
    long messages_before_ = 0;
};

inline double correlation(const cv::Mat& a, const cv::Mat& b) {
    cv::Scalar mean_a, std_a, mean_b, std_b;
    cv::meanStdDev(a, mean_a, std_a);
    cv::meanStdDev(b, mean_b, std_b);
    if (std_a[0] == 0 || std_b[0] == 0) return std_a[0] == std_b[0] && mean_a[0] == mean_b[0] ? 1.0 : 0.0;
    cv::Mat da, db;
    a.convertTo(da, CV_64F, 1, -mean_a[0]);
    b.convertTo(db, CV_64F, 1, -mean_b[0]);
    return da.dot(db) / (static_cast<double>(a.total()) * std_a[0] * std_b[0]);
}

}  // namespace saccade::test
