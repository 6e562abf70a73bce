// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// FOA selection on synthetic attention maps: the region's box, the fraction of the peak, the
// side bounds, the descending order and the inhibition of return with its decay.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "saccade/attention/foa.hpp"
#include "saccade/error.hpp"

namespace saccade {
namespace {

// A 40×30 map of a 640×480 input: one map pixel is 16 input pixels.
const cv::Size input(640, 480);
cv::Mat empty_map() { return cv::Mat::zeros(30, 40, CV_32F); }

void add_block(cv::Mat& map, cv::Rect where, float value) { map(where).setTo(value); }

// A round blob: value · exp(−d²/2σ²) around `centre`.
void add_blob(cv::Mat& map, cv::Point centre, float sigma, float value) {
    for (int y = 0; y < map.rows; ++y)
        for (int x = 0; x < map.cols; ++x) {
            const float d2 = float((x - centre.x) * (x - centre.x) + (y - centre.y) * (y - centre.y));
            map.at<float>(y, x) += value * std::exp(-d2 / (2 * sigma * sigma));
        }
}

bool contains(const cv::Rect& box, cv::Point2f p) { return box.contains(cv::Point(cvFloor(p.x), cvFloor(p.y))); }

TEST(Foa, BoxOfABlockIsItsCellsWithTheMargin) {
    cv::Mat map = empty_map();
    add_block(map, {10, 5, 4, 3}, 1.0f);  // input cells x ∈ [152, 216), y ∈ [72, 120)
    FoaSelector select(FoaConfig{});      // margin ¼ of the side on each end
    const auto region = select.next(map, input);
    ASSERT_TRUE(region);
    EXPECT_EQ(region->box, cv::Rect(136, 60, 96, 72));
    EXPECT_EQ(region->peak, cv::Point2f(160, 80));
    EXPECT_FLOAT_EQ(region->value, 1.0f);
    EXPECT_FALSE(select.next(map, input));  // the only region is inhibited now
}

TEST(Foa, RegionIsTheConnectedAreaAboveTheFractionOfThePeak) {
    cv::Mat map = empty_map();
    add_blob(map, {12, 14}, 3.0f, 1.0f);
    add_block(map, {30, 10, 3, 3}, 0.8f);  // above half the peak, but not connected to it
    FoaConfig config;
    config.margin = 0;
    config.min_side = 1;
    FoaSelector half(config);
    const auto wide = half.next(map, input);
    ASSERT_TRUE(wide);
    // exp(−d²/18) ≥ ½ for d ≤ 3.53 map pixels: 7 pixels across, 112 input pixels.
    EXPECT_EQ(wide->box.width, 7 * 16);
    EXPECT_EQ(wide->box.height, 7 * 16);
    EXPECT_TRUE(contains(wide->box, wide->peak));
    EXPECT_LT(wide->box.br().x, 30 * 16 - 8);  // the block stays out

    config.fraction = 0.9f;  // exp(−d²/18) ≥ 0.9 for d ≤ 1.37: 3 pixels across
    FoaSelector narrow(config);
    const auto small = narrow.next(map, input);
    ASSERT_TRUE(small);
    EXPECT_EQ(small->box.width, 3 * 16);
    EXPECT_EQ(small->peak, wide->peak);
}

TEST(Foa, RegionsOfOneMapComeInDescendingValueUntilNoneIsLeft) {
    cv::Mat map = empty_map();
    add_block(map, {30, 20, 2, 2}, 0.4f);
    add_block(map, {5, 5, 2, 2}, 1.0f);
    add_block(map, {20, 12, 2, 2}, 0.7f);
    FoaSelector select(FoaConfig{});
    const cv::Point2f expected[] = {{80, 80}, {320, 192}, {480, 320}};
    const float values[] = {1.0f, 0.7f, 0.4f};
    for (int i = 0; i < 3; ++i) {
        const auto region = select.next(map, input);
        ASSERT_TRUE(region) << i;
        EXPECT_EQ(region->peak, expected[i]);
        EXPECT_FLOAT_EQ(region->value, values[i]);
    }
    EXPECT_FALSE(select.next(map, input));
}

TEST(Foa, SideIsBoundedByMinAndMaxAndKeepsThePeakInsideTheImage) {
    FoaConfig config;
    config.min_side = 64;
    config.max_side = 200;
    cv::Mat dot = empty_map();
    dot.at<float>(15, 20) = 1.0f;  // a region of one map pixel: 16 + margin < 64
    auto region = FoaSelector(config).next(dot, input);
    ASSERT_TRUE(region);
    EXPECT_EQ(region->box, cv::Rect(320 - 8 - 24, 240 - 8 - 24, 64, 64));

    cv::Mat wide = empty_map();
    add_block(wide, {0, 0, 40, 30}, 0.5f);  // the whole map is one region
    wide.at<float>(15, 25) = 1.0f;          // its peak at input (400, 240), off the map's centre
    region = FoaSelector(config).next(wide, input);
    ASSERT_TRUE(region);
    EXPECT_EQ(region->box, cv::Rect(400 - 100, 240 - 100, 200, 200));  // cut around the peak

    cv::Mat corner = empty_map();
    corner.at<float>(29, 39) = 1.0f;
    region = FoaSelector(config).next(corner, input);
    ASSERT_TRUE(region);
    EXPECT_EQ(region->box, cv::Rect(640 - 64, 480 - 64, 64, 64));
}

TEST(Foa, MinSideLargerThanTheInputIsTheInput) {
    FoaConfig config;
    config.min_side = 1000;
    config.max_side = 1000;
    cv::Mat map = empty_map();
    map.at<float>(3, 3) = 1.0f;
    const auto region = FoaSelector(config).next(map, input);
    ASSERT_TRUE(region);
    EXPECT_EQ(region->box, cv::Rect(0, 0, 640, 480));
}

// Two regions, A of 1.0 and B of 0.6, far apart.
cv::Mat two_regions() {
    cv::Mat map = empty_map();
    add_block(map, {5, 5, 2, 2}, 1.0f);
    add_block(map, {30, 20, 2, 2}, 0.6f);
    return map;
}

TEST(Foa, InhibitionOfReturnFadesByTheDecayEachFrame) {
    const cv::Mat map = two_regions();
    FoaConfig config;
    config.ior_decay = 0.5f;
    FoaSelector select(config);
    EXPECT_FLOAT_EQ(select.next(map, input)->value, 1.0f);  // A
    select.decay();                                          // A weighed by 1 − ½
    EXPECT_FLOAT_EQ(select.next(map, input)->value, 0.6f);  // B beats A's 0.5
    select.decay();                                          // A by 1 − ¼, B by 1 − ½
    const auto again = select.next(map, input);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->peak, cv::Point2f(80, 80));
    EXPECT_FLOAT_EQ(again->value, 0.75f);
}

TEST(Foa, InhibitionOfReturnLastsWithDecayOneAndOneSelectionWithZero) {
    const cv::Mat map = two_regions();
    FoaConfig config;
    config.ior_decay = 1.0f;
    FoaSelector lasting(config);
    lasting.next(map, input);
    lasting.decay();
    lasting.next(map, input);
    lasting.decay();
    EXPECT_FALSE(lasting.next(map, input));

    config.ior_decay = 0.0f;
    FoaSelector fleeting(config);
    fleeting.next(map, input);
    fleeting.decay();
    EXPECT_FLOAT_EQ(fleeting.next(map, input)->value, 1.0f);  // A again, in full
}

TEST(Foa, InhibitionIsClearedWhenTheViewMovesOrTheMapSizeChanges) {
    const cv::Mat map = two_regions();
    FoaSelector select(FoaConfig{});
    select.next(map, input);
    select.next(map, input);
    EXPECT_FALSE(select.next(map, input));
    select.view_moved();
    EXPECT_FLOAT_EQ(select.next(map, input)->value, 1.0f);

    cv::Mat smaller;
    cv::resize(map, smaller, {20, 15}, 0, 0, cv::INTER_NEAREST);
    EXPECT_FLOAT_EQ(select.next(smaller, input)->value, 1.0f);
}

TEST(Foa, TopDownFoaFollowsTheTargetsSizeWithTheMargin) {
    const FoaConfig config;  // margin ¼, min_side 32, max_side 320
    EXPECT_EQ(top_down_foa({100, 100, 40, 20}, input, config), cv::Rect(90, 94, 60, 32));  // 30 high grows to 32
    // A near target is not cut to max_side, but to the image.
    EXPECT_EQ(top_down_foa({40, 0, 400, 300}, input, config), cv::Rect(0, 0, 600, 450));
    EXPECT_EQ(top_down_foa({600, 450, 40, 30}, input, config), cv::Rect(580, 435, 60, 45));  // shifted into the image
}

TEST(Foa, RejectsMapsThatAreNotAttentionMaps) {
    FoaSelector select(FoaConfig{});
    EXPECT_THROW(select.next(cv::Mat(), input), Error);
    EXPECT_THROW(select.next(cv::Mat::zeros(30, 40, CV_8U), input), Error);
    EXPECT_THROW(select.next(empty_map(), cv::Size(0, 480)), Error);
    EXPECT_FALSE(select.next(empty_map(), input));  // all zero: nothing to attend
}

}  // namespace
}  // namespace saccade
