// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// What makes the map a saliency map, on both backends: a small object's conspicuity does not
// depend on where it falls on the map's grid (the anti-aliased ⊕), no border attracts fixations
// by construction (frames of uniform random noise), and frames of any size from 64 pixels a side
// give maps.
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "saccade/saccade.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

struct Spread {
    double lowest = 1e300, highest = 0;
    void add(double v) {
        lowest = std::min(lowest, v);
        highest = std::max(highest, v);
    }
    double ratio() const { return highest / lowest; }
};

// A 12 × 4 bar moved over every position of one 16-pixel cell of the map level: the peak of its
// conspicuity map varies by at most 1.5× (Ī's by 2.6× while the maps were sampled, not low-passed,
// on their way to the map level).
void expect_conspicuity_independent_of_the_grid(Backend backend) {
    Pipeline pipeline(Config{}, backend);
    const std::array<std::pair<cv::Scalar, Feature>, 3> bars{
        {{cv::Scalar::all(255), Feature::intensity}, {cv::Scalar(0, 0, 255), Feature::color}, {cv::Scalar::all(255), Feature::orientation}}};
    for (const auto& [colour, feature] : bars) {
        Spread peak;
        for (int dy = 0; dy < 16; ++dy)
            for (int dx = 0; dx < 16; ++dx) {
                cv::Mat frame(480, 640, CV_8UC3, cv::Scalar::all(0));
                cv::rectangle(frame, cv::Rect(314 + dx, 238 + dy, 12, 4), colour, cv::FILLED);
                pipeline.reset();
                double value = 0;
                cv::minMaxLoc(pipeline.process(frame)[feature], nullptr, &value);
                peak.add(value);
            }
        EXPECT_LE(peak.ratio(), 1.5) << to_string(feature) << ": peak " << peak.lowest << " … " << peak.highest;
    }
}

TEST(MapQuality, ConspicuityDoesNotDependOnTheGridOnTheCpu) { expect_conspicuity_independent_of_the_grid(Backend::cpu); }

// Over frames of uniform random noise, which hold nothing salient anywhere, the five first
// fixations fall within 1/16 of the border at most 1.5 times as often as the border's share of
// the area.
void expect_no_border_pull(Backend backend) {
    Pipeline pipeline(Config{}, backend);
    cv::RNG random(20261218);
    const cv::Size size(640, 480);
    const int bx = size.width / 16, by = size.height / 16;
    int near_border = 0, fixations = 0;
    for (int i = 0; i < 40; ++i) {
        cv::Mat frame(size, CV_8UC3);
        random.fill(frame, cv::RNG::UNIFORM, 0, 256);
        pipeline.reset();
        const Maps& maps = pipeline.process(frame);
        for (const Fixation& f : attend(maps, maps.saliency, 5)) {
            ++fixations;
            near_border += f.position.x < bx || f.position.x >= size.width - bx || f.position.y < by || f.position.y >= size.height - by;
        }
    }
    ASSERT_EQ(fixations, 200);
    const double border_area = 1.0 - (1.0 - 2.0 / 16) * (1.0 - 2.0 / 16);
    const double share = static_cast<double>(near_border) / fixations;
    EXPECT_LE(share, 1.5 * border_area) << near_border << " of " << fixations << " fixations near the border";
}

TEST(MapQuality, NoBorderPullOnTheCpu) { expect_no_border_pull(Backend::cpu); }

// A 320 × 240 camera, HappyFish.jpg's 259 × 194 and 200 × 150 run the scales an octave lower
// (feature_maps.adapt), 64 × 64 two; the maps are of the frame's size over 2^map_level.
void expect_maps_of_small_frames(Backend backend) {
    Pipeline pipeline(Config{}, backend);
    for (const cv::Size size : {cv::Size(320, 240), cv::Size(259, 194), cv::Size(200, 150), cv::Size(64, 64)}) {
        cv::Mat frame(size, CV_8UC3);
        cv::RNG(size.area()).fill(frame, cv::RNG::UNIFORM, 0, 256);
        cv::circle(frame, {size.width / 3, size.height / 2}, size.height / 8, cv::Scalar(0, 0, 255), cv::FILLED);
        const Maps& maps = pipeline.process(frame);
        const int level = std::min(size.width, size.height) >= 128 ? 3 : 2;
        EXPECT_EQ(maps.map_level, level) << size;
        const int step = 1 << level;
        EXPECT_EQ(maps.saliency.size(), cv::Size((size.width + step - 1) / step, (size.height + step - 1) / step)) << size;
        double low = 0, high = 0;
        cv::minMaxLoc(maps.saliency, &low, &high);
        EXPECT_TRUE(std::isfinite(low) && std::isfinite(high) && high > low) << size;
    }
}

TEST(MapQuality, FramesOfAnySizeFrom64PixelsGiveMapsOnTheCpu) { expect_maps_of_small_frames(Backend::cpu); }

class VulkanMapQuality : public test::VulkanTest {};

TEST_F(VulkanMapQuality, ConspicuityDoesNotDependOnTheGrid) { expect_conspicuity_independent_of_the_grid(Backend::vulkan); }
TEST_F(VulkanMapQuality, NoBorderPull) { expect_no_border_pull(Backend::vulkan); }
TEST_F(VulkanMapQuality, FramesOfAnySizeFrom64PixelsGiveMaps) { expect_maps_of_small_frames(Backend::vulkan); }

}  // namespace
}  // namespace saccade
