// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Attention with the goncalves model: the monitor profile over a static scene visits every region
// and none twice in a row; the search profile, given a target's model, attends the target first
// among distractors that win without the model.
#include <set>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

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

// Two kinds of object: checkerboards of dark and mid grey, strong in I^(1) and I^(2), and soft
// bright blobs, strong in I^(0).
cv::Mat search_scene(const std::vector<cv::Point>& blobs, const std::vector<cv::Point>& checkerboards) {
    cv::Mat scene(480, 640, CV_8UC3, cv::Scalar(90, 90, 90));
    for (const cv::Point& d : checkerboards)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 2; ++i)
                cv::rectangle(scene, {d.x - 80 + 80 * i, d.y - 60 + 60 * j, 80, 60}, cv::Scalar::all((i + j) % 2 ? 120 : 0), cv::FILLED);
    cv::Mat blob(scene.size(), CV_8UC3, cv::Scalar(0, 0, 0));
    for (const cv::Point& b : blobs) cv::circle(blob, b, 90, {165, 165, 165}, cv::FILLED);
    cv::GaussianBlur(blob, blob, {0, 0}, 60);
    return scene + blob;
}

// The first fixation of the search profile with the model of the object at `example_box` in the
// example scene.
cv::Point2f first_fixation(const Config& config, const cv::Mat& example, const cv::Rect& example_box, const cv::Mat& scene) {
    FoveaPipeline pipeline(config);
    const FeatureModel model = feature_model(pipeline.process(example), example_box);
    pipeline.reset();
    FoveaAttention attention(config.goncalves);
    const TaskWeights weights = search_weights(config.goncalves.profiles.search, model);
    return attention.attend(pipeline.process(scene, attention.inputs(weights))).position;
}

double distance_to_nearest(cv::Point2f p, const std::vector<cv::Point>& objects) {
    double nearest = 1e9;
    for (const cv::Point& o : objects) nearest = std::min(nearest, cv::norm(p - cv::Point2f(o)));
    return nearest;
}

// Either kind is found first when searched for, in the same scene: the model, not the
// strength of the features, decides.
TEST(FoveaSearch, TheObjectWithTheSearchedFeaturesIsAttendedFirst) {
    const Config config = goncalves_config();
    const cv::Mat example = search_scene({{480, 120}}, {{160, 340}});
    const std::vector<cv::Point> blobs{{140, 120}, {520, 380}}, checkerboards{{480, 110}, {200, 360}};
    const cv::Mat scene = search_scene(blobs, checkerboards);
    const cv::Point2f blob = first_fixation(config, example, {420, 60, 120, 120}, scene);
    EXPECT_LE(distance_to_nearest(blob, blobs), 90) << "searching a blob (radius 90), found " << blob;
    const cv::Point2f checkerboard = first_fixation(config, example, {80, 280, 160, 120}, scene);
    EXPECT_LE(distance_to_nearest(checkerboard, checkerboards), 100) << "searching a checkerboard (160 × 120), found "
                                                                      << checkerboard;
}

TEST(FoveaAttentionChecks, MapsOfAnotherFoveaAreAnError) {
    FoveaAttention attention(GoncalvesConfig{});
    EXPECT_THROW(attention.attend(FoveaMaps{}), Error);
    Config small = goncalves_config();
    small.goncalves.size = 8;
    FoveaPipeline pipeline(small);
    EXPECT_THROW(attention.attend(pipeline.process(monitored_scene())), Error);
    EXPECT_THROW(feature_model(pipeline.process(monitored_scene()), {0, 0, 2, 2}), Error);
}

}  // namespace
}  // namespace saccade
