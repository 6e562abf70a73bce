// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Attention with the goncalves model: the monitor profile over a static scene visits every region
// and none twice in a row; the search profile, given a target's colour model, attends the target
// first among distractors that win without the model.
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "saccade/attention/colour_model.hpp"
#include "saccade/attention/fovea_attention.hpp"
#include "goncalves_test_support.hpp"
#include "saccade/saccade.hpp"

namespace saccade {
namespace {

using test::goncalves_config;

// Grey with noise, two bright squares, a dark disk and a bar: a still scene to monitor.
cv::Mat monitored_scene() {
    cv::Mat scene(480, 640, CV_8UC3);
    cv::RNG(11).fill(scene, cv::RNG::UNIFORM, 100, 130);
    cv::rectangle(scene, {60, 60, 80, 60}, {240, 240, 240}, cv::FILLED);
    cv::rectangle(scene, {420, 300, 100, 90}, {220, 220, 220}, cv::FILLED);
    cv::circle(scene, {480, 100}, 40, {10, 10, 10}, cv::FILLED);
    cv::rectangle(scene, {150, 380, 260, 20}, {250, 250, 250}, cv::FILLED);
    return scene;
}

TEST(FoveaMonitor, VisitsEveryRegionAndNoneTwiceInARow) {
    const Config config = goncalves_config();
    FoveaPipeline pipeline(config);
    FoveaAttention attention(config.goncalves);
    const cv::Mat scene = monitored_scene();
    const int regions = config.goncalves.size * config.goncalves.size;
    std::set<std::pair<int, int>> visited;
    cv::Point last(-1, -1);
    int fixations = 0, first_round = 0;
    for (; fixations < 3 * regions; ++fixations) {
        const FoveaMaps& maps = pipeline.process(scene, attention.inputs(config.goncalves.profiles.monitor));
        const FoveaFixation f = attention.attend(maps);
        EXPECT_NE(f.region, last) << "fixation " << fixations << " stayed in region " << f.region;
        if (fixations == 0) EXPECT_TRUE(cv::Rect(420, 300, 100, 90).contains(f.position)) << "the largest square first: " << f.position;
        last = f.region;
        visited.insert({f.region.x, f.region.y});
        if (visited.size() == static_cast<std::size_t>(regions) && first_round == 0) first_round = fixations + 1;
    }
    EXPECT_EQ(visited.size(), static_cast<std::size_t>(regions));
    std::cout << "every one of the " << regions << " regions visited after " << first_round << " fixations\n";
}

// Red and green squares on grey, and a larger white one that wins on intensity features alone.
cv::Mat search_scene(const std::vector<cv::Point>& reds, const std::vector<cv::Point>& greens, cv::Point white) {
    cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
    for (const cv::Point& c : reds) cv::rectangle(scene, {c.x - 30, c.y - 30, 60, 60}, {0, 0, 220}, cv::FILLED);
    for (const cv::Point& c : greens) cv::rectangle(scene, {c.x - 30, c.y - 30, 60, 60}, {0, 200, 0}, cv::FILLED);
    cv::rectangle(scene, {white.x - 50, white.y - 50, 100, 100}, {255, 255, 255}, cv::FILLED);
    return scene;
}

// The first fixation of the search profile over `scene`, with the low-level weights W of a colour
// model (none: W = 1).
cv::Point2f first_fixation(const Config& config, const cv::Mat& scene, const ColourModel* model) {
    FoveaPipeline pipeline(config);
    FoveaAttention attention(config.goncalves);
    FoveaInputs inputs = attention.inputs(config.goncalves.profiles.search);
    if (model) inputs.W = model->likelihood(scene, config.goncalves.size);
    return attention.attend(pipeline.process(scene, inputs)).position;
}

double distance_to_nearest(cv::Point2f p, const std::vector<cv::Point>& objects) {
    double nearest = 1e9;
    for (const cv::Point& o : objects) nearest = std::min(nearest, cv::norm(p - cv::Point2f(o)));
    return nearest;
}

// Sec. 6's top-down search: the likelihood that the model appears in each region weights its
// features. Either colour is found first when searched for, in the same scene, where without a
// model the white square wins: the model, not the strength of the features, decides.
TEST(FoveaSearch, TheObjectOfTheSearchedModelIsAttendedFirst) {
    const Config config = goncalves_config();
    const cv::Mat example = search_scene({{140, 120}}, {{500, 360}}, {460, 120});
    const ColourModel red(example, {110, 90, 60, 60}), green(example, {470, 330, 60, 60});
    const std::vector<cv::Point> reds{{100, 380}, {560, 240}}, greens{{300, 100}, {260, 330}};
    const cv::Point white(460, 380);
    const cv::Mat scene = search_scene(reds, greens, white);
    EXPECT_LE(distance_to_nearest(first_fixation(config, scene, nullptr), {white}), 70) << "without a model, the white square";
    const cv::Point2f found_red = first_fixation(config, scene, &red);
    EXPECT_LE(distance_to_nearest(found_red, reds), 42) << "searching red, found " << found_red;
    const cv::Point2f found_green = first_fixation(config, scene, &green);
    EXPECT_LE(distance_to_nearest(found_green, greens), 42) << "searching green, found " << found_green;
}

// The likelihood per region: 1 where only the object's colour is, little where the colour is
// common in the frame, and the refusals.
TEST(ColourModel, ScoresTheObjectsColoursByHowRareTheyAreInTheFrame) {
    const cv::Mat example = search_scene({{140, 120}}, {{500, 360}}, {460, 120});
    const ColourModel red(example, {110, 90, 60, 60});
    const cv::Mat L = red.likelihood(example, 16);  // regions of 40 × 30 pixels
    ASSERT_EQ(L.size(), cv::Size(16, 16));
    ASSERT_EQ(L.type(), CV_32F);
    EXPECT_FLOAT_EQ(L.at<float>(4, 3), 1.0f) << "region (3, 4) lies inside the red square";
    EXPECT_FLOAT_EQ(L.at<float>(12, 12), 0.0f) << "inside the green square";
    EXPECT_FLOAT_EQ(L.at<float>(4, 11), 0.0f) << "inside the white square";
    EXPECT_FLOAT_EQ(L.at<float>(15, 0), 0.0f) << "the grey of the background, of which the box holds none";

    // A box half on the background holds half of the frame's red, and of its grey so little that
    // the grey scores almost nothing.
    const ColourModel half(example, {80, 90, 60, 60});
    const cv::Mat H = half.likelihood(example, 16);
    EXPECT_FLOAT_EQ(H.at<float>(4, 3), 0.5f);
    EXPECT_GT(H.at<float>(15, 0), 0.0f);
    EXPECT_LT(H.at<float>(15, 0), 0.01f);

    EXPECT_THROW(ColourModel(example, {700, 10, 20, 20}), Error);
    EXPECT_THROW(ColourModel(cv::Mat(), {0, 0, 2, 2}), Error);
    cv::Mat grey;
    cv::cvtColor(example, grey, cv::COLOR_BGR2GRAY);
    EXPECT_THROW(ColourModel(grey, {0, 0, 2, 2}), Error);
    EXPECT_THROW(red.likelihood(grey, 16), Error);
    EXPECT_THROW(red.likelihood(cv::Mat(8, 8, CV_8UC3), 16), Error);
}

TEST(FoveaAttentionChecks, MapsOfAnotherFoveaAreAnError) {
    FoveaAttention attention(GoncalvesConfig{});
    EXPECT_THROW(attention.attend(FoveaMaps{}), Error);
    Config small = goncalves_config();
    small.goncalves.size = 8;
    FoveaPipeline pipeline(small);
    EXPECT_THROW(attention.attend(pipeline.process(monitored_scene())), Error);
}

}  // namespace
}  // namespace saccade
