// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The CPU kernels in Highway (src/cpu/channels_row.cpp, local_maxima.cpp, gabor_separable.cpp)
// run in the widest SIMD the machine has; each target must give the same floats, so that the
// maps do not depend on the machine.
#include <gtest/gtest.h>

#include <hwy/targets.h>
#include <opencv2/imgproc.hpp>

#include "saccade/saccade.hpp"

namespace saccade {
namespace {

// A frame with colour, edges of every orientation and a width that leaves each SIMD width a tail.
cv::Mat test_frame() {
    cv::Mat frame(243, 333, CV_8UC3);
    cv::RNG rng(15);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    cv::GaussianBlur(frame, frame, {0, 0}, 3.0);
    cv::rectangle(frame, {40, 30, 60, 12}, {0, 0, 255}, cv::FILLED);
    cv::line(frame, {200, 50}, {260, 140}, {0, 255, 0}, 5);
    cv::circle(frame, {120, 180}, 25, {255, 255, 255}, cv::FILLED);
    return frame;
}

// Highway dispatches to `target` alone while this lives.
struct TargetForTest {
    explicit TargetForTest(std::int64_t target) { hwy::SetSupportedTargetsForTest(target); }
    ~TargetForTest() { hwy::SetSupportedTargetsForTest(0); }
    TargetForTest(const TargetForTest&) = delete;
    TargetForTest& operator=(const TargetForTest&) = delete;
};

std::vector<cv::Mat> maps_on_cpu(const cv::Mat& frame) {
    Pipeline pipeline(Config{}, Backend::cpu, PipelineOptions{.keep_features = true});
    pipeline.process(frame);
    const Maps& maps = pipeline.process(frame);  // the second frame: surprise has a prior
    std::vector<cv::Mat> all{maps.saliency.clone(), maps.surprise.clone()};
    for (const cv::Mat& c : maps.conspicuity) all.push_back(c.clone());
    for (const FeatureMap& f : maps.features) all.push_back(f.map.clone());
    return all;
}

TEST(CpuSimd, EveryTargetGivesTheSameMapsBitForBit) {
    const cv::Mat frame = test_frame();
    const std::vector<cv::Mat> best = maps_on_cpu(frame);
    const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
    if (targets.size() < 2) GTEST_SKIP() << "one SIMD target on this machine: " << hwy::TargetName(targets.front());
    for (const std::int64_t target : targets) {
        const TargetForTest only(target);
        ASSERT_EQ(hwy::SupportedTargets(), target);
        const std::vector<cv::Mat> maps = maps_on_cpu(frame);
        ASSERT_EQ(maps.size(), best.size());
        for (std::size_t k = 0; k < maps.size(); ++k) {
            ASSERT_EQ(maps[k].size(), best[k].size());
            EXPECT_EQ(cv::norm(maps[k], best[k], cv::NORM_INF), 0.0) << hwy::TargetName(target) << ", map " << k;
        }
        EXPECT_GT(cv::norm(maps[0], cv::NORM_INF), 0.0) << hwy::TargetName(target);
    }
}

}  // namespace
}  // namespace saccade
