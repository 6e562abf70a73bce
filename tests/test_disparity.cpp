// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The goncalves model's stereo disparity D on the CPU (src/cpu/disparity.cpp): a texture shifted
// by a known number of pixels in the right image gives that disparity, worked out by hand below
// for a geometry whose cells are whole pixels; no shift and no right image give D = 0; a right
// image that does not match the frame is refused.
#include <array>
#include <initializer_list>
#include <utility>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "goncalves_test_support.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"

namespace saccade {
namespace {

using test::error_of;

// 256 × 256 in 3 levels of 16 × 16 cells around the image centre: windows 256, 64 and 16 pixels
// wide, cells of W_0/16 = 16, 4 and 1 pixels; disparity_range 2 (32 pixels), patch radius 1.
Config stereo_config() {
    Config config = test::goncalves_config();
    config.goncalves.levels = 3;
    config.goncalves.disparity_range = 2;
    config.goncalves.disparity_patch = 1;
    return config;
}

cv::Mat texture(int seed) {
    cv::Mat image(256, 256, CV_8UC3);
    cv::RNG(seed).fill(image, cv::RNG::UNIFORM, 0, 256);
    return image;
}

// Blocks of 4 × 4 pixels of 128 ± 64, random, but with as many + as − in every 4 × 16 strip of
// 4 blocks that starts on a row multiple of 16: every 16 × 16 cell of level 0 whose columns start
// on a multiple of 4 has the mean 128, so level 0 sees no texture, and level 1's 4-pixel cells
// see one block each.
cv::Mat balanced_blocks(int seed) {
    cv::Mat image(256, 256, CV_8UC3);
    cv::RNG rng(seed);
    for (int bx = 0; bx < 64; ++bx)
        for (int band = 0; band < 16; ++band) {
            std::array<int, 4> signs{1, 1, -1, -1};
            for (int i = 3; i > 0; --i) std::swap(signs[i], signs[rng.uniform(0, i + 1)]);
            for (int b = 0; b < 4; ++b) image(cv::Rect(4 * bx, 16 * band + 4 * b, 4, 4)).setTo(cv::Scalar::all(128 + 64 * signs[b]));
        }
    return image;
}

// The right camera's view of `left` with every point `s` pixels further left: right(x) =
// left(x + s); the strip the left image does not show is `revealed`.
cv::Mat shifted_right(const cv::Mat& left, int s, const cv::Mat& revealed) {
    cv::Mat right = revealed.clone();
    left.colRange(s, left.cols).copyTo(right.colRange(0, left.cols - s));
    return right;
}

// D over some columns of a level, all of them `D` exactly.
struct Expected {
    int level;
    cv::Range columns;
    float D;
    const char* what;
};

// The pair's D on the CPU, against what is expected where.
void expect_disparity(const cv::Mat& left, const cv::Mat& right, std::initializer_list<Expected> expected) {
    FoveaPipeline pipeline(stereo_config(), Backend::cpu);
    FoveaInputs inputs;
    inputs.right = right;
    const FoveaMaps& f = pipeline.process(left, inputs);
    for (const Expected& e : expected) {
        const cv::Mat map = f.level(f.D, e.level).colRange(e.columns);
        for (int y = 0; y < map.rows; ++y)
            for (int x = 0; x < map.cols; ++x)
                EXPECT_EQ(map.at<float>(y, x), e.D) << e.what << ", level " << e.level << " (" << e.columns.start + x << ", " << y << ")";
    }
}

FoveaInputs stereo(const cv::Mat& right) {
    FoveaInputs inputs;
    inputs.right = right;
    return inputs;
}

// A shift of 16 pixels, one level-0 cell: D = 16 / (R·16) = 0.5.
//  Level 0: left cell i is right cell i − 1, so d = 1 costs 0 where the patch (i ± 1) and its I^(2)
//  (± 4 cells, σ = 1) see neither border: i = 5 … 10 (every row: the shift is horizontal, so rows
//  reflect alike). In cells 0 and 1 only the shift 0 keeps the patch inside the level.
//  Level 1: p = round(1·256/64) = 4 from parents 6 … 9; cells 9, 10 compare 0 … 8 and find 4 at
//  cost 0; in cells 0 … 4 the patch shifted by p leaves the level, and they keep p; D = 4·64/512.
//  Level 2: p = round(4·64/16) = 16 = the window's width: every cell keeps p; D = 16·16/512.
TEST(FoveaDisparity, AShiftOfOneCoarseCellGivesItsDisparityOnEveryLevel) {
    const cv::Mat left = texture(1);
    expect_disparity(left, shifted_right(left, 16, texture(99)),
                     {{0, {5, 11}, 0.5f, "found"}, {0, {0, 2}, 0.0f, "left border"}, {1, {0, 5}, 0.5f, "kept"},
                      {1, {9, 11}, 0.5f, "found"}, {2, {0, 16}, 0.5f, "kept"}});
}

// A shift of 4 pixels, a quarter of a level-0 cell: D = 4 / 32 = 0.125, on balanced blocks.
//  Level 0: every cell's mean is 128 in both images, so I^(2) is the same everywhere on both, all
//  shifts cost the same and the predicted 0 wins.
//  Level 1: p = 0, candidates 0 … 4; left cell i is right cell i − 1 (4-pixel cells): d = 1 costs 0
//  for i = 6 … 10 (the patch and its I^(2) inside the level on both sides).
//  Level 2 (1-pixel cells): p = round(1·64/16) = 4 from parents 6 … 9, candidates 0 … 8; cells 9
//  and 10 find 4 at cost 0, cells 0 … 4 cannot compare p and keep it.
TEST(FoveaDisparity, AShiftOfAQuarterCellIsRefinedOnTheFinerLevels) {
    const cv::Mat left = balanced_blocks(2);
    expect_disparity(left, shifted_right(left, 4, balanced_blocks(99)),
                     {{0, {0, 16}, 0.0f, "no texture"}, {1, {6, 11}, 0.125f, "found"}, {2, {0, 5}, 0.125f, "kept"},
                      {2, {9, 11}, 0.125f, "found"}});
}

// A real scene, where cells do not fall on whole pixels: the default 4 levels of a 640 × 480
// frame (cells 40, 11.7, 3.4 and 1 pixels wide) shifted 4 pixels, D = 4/80. Level 0 cannot tell
// 4 pixels from 0; the finer levels refine it. Measured shares within 0.02 (1.6 pixels) of 0.05:
// 0.79 on level 2 and 0.97 on level 3 (docs/model-goncalves.md has the other shifts).
TEST(FoveaDisparity, OnARealSceneTheFinestLevelsRefineASmallShift) {
    cv::Mat frame, right;
    cv::resize(cv::imread(test::data_file("fruits.jpg").string(), cv::IMREAD_COLOR), frame, {640, 480}, 0, 0, cv::INTER_AREA);
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -4, 0, 1, 0);
    cv::warpAffine(frame, right, shift, frame.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
    FoveaPipeline pipeline(test::goncalves_config(), Backend::cpu);
    FoveaInputs inputs;
    inputs.right = right;
    const FoveaMaps& f = pipeline.process(frame, inputs);
    const auto share_near = [&](int k) {
        const cv::Mat error = cv::abs(f.level(f.D, k) - 0.05f);
        return cv::countNonZero(error < 0.02f) / static_cast<double>(error.total());
    };
    EXPECT_EQ(cv::countNonZero(f.level(f.D, 0)), 0);
    EXPECT_GE(share_near(2), 0.75);
    EXPECT_GE(share_near(3), 0.9);
}

TEST(FoveaDisparity, NoShiftAndNoRightImageGiveZero) {
    const Config config = test::goncalves_config();  // the default 4 levels
    cv::Mat frame;
    cv::resize(cv::imread(test::data_file("fruits.jpg").string(), cv::IMREAD_COLOR), frame, {640, 480}, 0, 0, cv::INTER_AREA);
    FoveaInputs avoid;  // w_D = 3
    avoid.weights = config.goncalves.profiles.avoid;
    FoveaPipeline mono(config, Backend::cpu);
    const FoveaMaps& m = mono.process(frame, avoid);
    EXPECT_TRUE(m.I2_right.empty());
    EXPECT_EQ(cv::countNonZero(m.D), 0);
    FoveaInputs same = avoid;
    same.right = frame.clone();
    FoveaPipeline pair(config, Backend::cpu);
    const FoveaMaps& p = pair.process(frame, same);
    EXPECT_EQ(cv::norm(p.I2_right, m.I2, cv::NORM_INF), 0);
    EXPECT_GT(cv::countNonZero(p.I2), 0);
    EXPECT_EQ(cv::countNonZero(p.D), 0);
    EXPECT_EQ(cv::norm(p.S, m.S, cv::NORM_INF), 0);
}

TEST(FoveaDisparity, DEntersTheSalienceWithItsWeight) {
    const cv::Mat left = texture(3);
    const Config config = stereo_config();
    FoveaInputs avoid = stereo(shifted_right(left, 16, texture(99)));
    avoid.weights = config.goncalves.profiles.avoid;
    FoveaPipeline pair(config, Backend::cpu);
    const FoveaMaps& p = pair.process(left, avoid);
    ASSERT_GT(cv::countNonZero(p.D), 0);
    avoid.right = cv::Mat();
    FoveaPipeline mono(config, Backend::cpu);
    const FoveaMaps& m = mono.process(left, avoid);
    EXPECT_LE(cv::norm(p.S - m.S, 3.0f * p.D, cv::NORM_INF), 1e-5);  // w_D = 3 in the avoid profile
}

TEST(FoveaDisparity, ARightImageUnlikeTheFrameIsRefused) {
    FoveaPipeline pipeline(stereo_config(), Backend::cpu);
    const cv::Mat left = texture(4);
    EXPECT_EQ(error_of([&] { pipeline.process(left, stereo(cv::Mat(200, 256, CV_8UC3, cv::Scalar::all(0)))); }),
              "fovea input right is 256×200 CV_8UC3: the frame's 256×256 CV_8UC3 expected (a rectified stereo pair)");
    cv::Mat grey;
    cv::cvtColor(left, grey, cv::COLOR_BGR2GRAY);
    EXPECT_EQ(error_of([&] { pipeline.process(left, stereo(grey)); }),
              "fovea input right is 256×256 CV_8UC1: the frame's 256×256 CV_8UC3 expected (a rectified stereo pair)");
    // A grey pair is converted like the frame: the same as its BGR pair.
    cv::Mat grey_right;
    cv::cvtColor(shifted_right(left, 16, texture(99)), grey_right, cv::COLOR_BGR2GRAY);
    const cv::Mat D = pipeline.process(grey, stereo(grey_right)).D.clone();
    cv::Mat bgr, bgr_right;
    cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
    cv::cvtColor(grey_right, bgr_right, cv::COLOR_GRAY2BGR);
    EXPECT_EQ(cv::norm(D, pipeline.process(bgr, stereo(bgr_right)).D, cv::NORM_INF), 0);
    EXPECT_GT(cv::countNonZero(D), 0);
}

}  // namespace
}  // namespace saccade
