// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The task frame on video: the camera's pose from a marker fixed in the scene (WorldMarker), when
// it counts as moved, and `saccade run` tracking a target in the marker's frame while the camera
// moves, on frames the simulated world renders.
#include <algorithm>
#include <fstream>
#include <numbers>
#include <tuple>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <opencv2/imgcodecs.hpp>

#include "saccade/attention/world_marker.hpp"
#include "program_fixture.hpp"
#include "sim/props.hpp"
#include "sim/scene.hpp"

namespace saccade {
namespace {

using namespace saccade::test;

// Two signs facing a camera that looks along +X from x = 1, 2–2.4 m away: the world marker (id 0,
// a marker of 0.4 m: a single marker's orientation is its pose's weak part) and the target (id 1,
// a marker of 0.2 m).
struct MarkerScene {
    static constexpr double fraction = 0.4, world_marker_length = 0.4, target_length = 0.2;
    const glm::dvec3 world_marker{3.0, 0.45, 1.2}, target{3.4, -0.55, 1.2};
    Scene scene;

    MarkerScene() {
        for (const auto& [id, centre, length] : {std::tuple{0, world_marker, world_marker_length}, std::tuple{1, target, target_length}})
            scene.panels.push_back(upright_panel(centre, std::numbers::pi, length / fraction, length / fraction,
                                                 sign_texture(id, "DICT_4X4_50", fraction)));
    }
    // The camera at y, looking along +X (heading 0) or along −X (heading π, away from the signs).
    RobotState robot(double y, double heading = 0) const { return {.x = 1.0, .y = y, .heading = heading}; }
    cv::Mat view(const RobotState& robot) const {
        cv::Mat image;
        render(scene, robot.camera(), PinholeCamera{}, image);
        return image;
    }
    // The target in the world marker's frame: x to its right (world −Y), y up (+Z), z out of its face (−X).
    Eigen::Vector3d target_in_marker_frame() const {
        const glm::dvec3 d = target - world_marker;
        return {-d.y, d.z, -d.x};
    }
};

TEST(WorldMarker, GivesTheCameraPoseInTheMarkersFrame) {
    const MarkerScene world;
    WorldMarker marker({.id = 0, .marker_length = MarkerScene::world_marker_length}, PinholeCamera{});
    const auto left_seen = marker.locate(world.view(world.robot(0.3)));
    const auto right_seen = marker.locate(world.view(world.robot(-0.3)));
    ASSERT_TRUE(left_seen && right_seen);
    const Eigen::Isometry3d* left = &left_seen->camera_pose;
    const Eigen::Isometry3d* right = &right_seen->camera_pose;
    // The camera's centre is at the camera's distance from the marker, and 0.6 m to its right
    // (the marker's x) when it is 0.6 m further along world −Y.
    const glm::dvec3 centre = world.robot(0.3).camera().centre;
    EXPECT_NEAR(left->translation().norm(), glm::length(centre - world.world_marker), 0.03);
    EXPECT_NEAR(right->translation().x() - left->translation().x(), 0.6, 0.03);
    EXPECT_NEAR(right->translation().y() - left->translation().y(), 0.0, 0.03);
    EXPECT_FALSE(marker.locate(world.view(world.robot(0.0, std::numbers::pi)))) << "looking away from the marker";
    WorldMarker other({.id = 5, .marker_length = MarkerScene::world_marker_length}, PinholeCamera{});
    EXPECT_FALSE(other.locate(world.view(world.robot(0.3)))) << "marker 5 is not in the scene";
}

TEST(WorldMarker, ViewMovedWhereASideOfTheBoxMovedBeyondStillPixels) {
    const cv::Rect still(100, 80, 40, 40);
    EXPECT_FALSE(view_moved(still, still + cv::Point(2, -2), 2.0));
    EXPECT_FALSE(view_moved(still, cv::Rect(99, 81, 42, 39), 2.0));
    EXPECT_TRUE(view_moved(still, still + cv::Point(3, 0), 2.0));
    EXPECT_TRUE(view_moved(still, still + cv::Point(0, -3), 2.0));
    EXPECT_TRUE(view_moved(still, cv::Rect(100, 80, 43, 40), 2.0)) << "nearer: the box grows";
}

// On noisy renders of one view the marker's box stays within still_pixels; 5 cm to the side it
// does not (at 2 m, 13 pixels).
TEST(WorldMarker, ImageNoiseIsNoMoveAndASmallMoveIs) {
    const MarkerScene world;
    WorldMarker marker({.id = 0, .marker_length = MarkerScene::world_marker_length}, PinholeCamera{});
    const auto noisy = [&](double y, int seed) {
        const cv::Mat image = world.view(world.robot(y));
        cv::Mat noise(image.size(), CV_16SC3), noisy;
        cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0, 4);
        cv::add(image, noise, noisy, cv::noArray(), CV_8UC3);
        return marker.locate(noisy);
    };
    const auto first = noisy(0.0, 1);
    ASSERT_TRUE(first);
    for (int seed = 2; seed < 8; ++seed) {
        const auto again = noisy(0.0, seed);
        ASSERT_TRUE(again);
        EXPECT_FALSE(view_moved(first->box, again->box, WorldMarkerConfig{}.still_pixels)) << first->box << " " << again->box;
    }
    const auto moved = noisy(-0.05, 9);
    ASSERT_TRUE(moved);
    EXPECT_TRUE(view_moved(first->box, moved->box, WorldMarkerConfig{}.still_pixels)) << first->box << " " << moved->box;
}

class WorldMarkerRun : public ProgramFixture {
protected:
    // 10 frames of a still camera, in which the bottom-up search finds the target (while the view
    // moves, each frame's FOA is the most salient region again: the inhibition of return holds
    // only while the view is still), then 40 while the camera slides 0.8 m along world −Y.
    void render_frames() const {
        const MarkerScene world;
        fs::create_directories(temp("frames"));
        for (int i = 0; i < 50; ++i)
            cv::imwrite((temp("frames") / cv::format("%03d.png", i)).string(),
                        world.view(world.robot(0.4 - 0.02 * std::max(0, i - 10))));
    }
    // `saccade run` over the frames with the target task, with or without the world marker: the
    // timeline.
    std::vector<json> timeline(bool with_world_marker) const {
        const fs::path task = temp("task.yaml"), folder = temp(with_world_marker ? "with" : "without");
        std::ofstream(task) << "targets:\n  - {name: target, detector: aruco, identity: 1, marker_length: 0.2}\n"
                               "camera: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n"
                               "foa: {map: saliency, margin: 0.75}\n"
                            << (with_world_marker ? "world_marker: {id: 0, marker_length: 0.4}\n" : "");
        const ProgramResult result =
            run("run --quiet --input " + quoted(temp("frames")) + " --task " + quoted(task) + " --out " + quoted(folder));
        EXPECT_EQ(result.status, 0) << result.err;
        return json_lines(read_text(folder / "timeline.jsonl"));
    }
    // The target's estimates.
    static std::vector<Eigen::Vector3d> estimates(const std::vector<json>& lines) {
        std::vector<Eigen::Vector3d> found;
        for (const json& line : lines)
            if (!line["estimate"].is_null()) found.emplace_back(line["estimate"][0], line["estimate"][1], line["estimate"][2]);
        return found;
    }
    // The frames in [first, end) that the timeline says the view moved in.
    static long moved_frames(const std::vector<json>& lines, std::size_t first, std::size_t end) {
        return std::count_if(lines.begin() + static_cast<long>(first), lines.begin() + static_cast<long>(end),
                             [](const json& line) { return line["view_moved"].get<bool>(); });
    }
};

// The target stands still; the camera moves. In the world marker's frame its estimate stays where
// it is (within 5 cm while the camera slides 0.8 m), and the view counts as moved while it slides;
// in the camera's frame the estimate slides with the camera, and the view never counts as moved.
TEST_F(WorldMarkerRun, TracksTheTargetInTheMarkersFrameWhileTheCameraMoves) {
    render_frames();
    const std::vector<json> with = timeline(true);
    ASSERT_EQ(with.size(), 50u);
    const auto in_marker_frame = estimates(with);
    ASSERT_GE(in_marker_frame.size(), 40u) << "frames with a track";
    const Eigen::Vector3d truth = MarkerScene().target_in_marker_frame();
    for (const Eigen::Vector3d& e : in_marker_frame) EXPECT_LT((e - truth).norm(), 0.05) << e.transpose();
    // The marker's box moves about 5 pixels a frame while the camera slides.
    EXPECT_EQ(moved_frames(with, 0, 11), 0) << "the still frames";
    EXPECT_GE(moved_frames(with, 11, 50), 35) << "of the 39 frames while the camera slides";

    const std::vector<json> without = timeline(false);
    const auto in_camera_frame = estimates(without);
    ASSERT_GE(in_camera_frame.size(), 40u);
    const auto [lowest, highest] = std::ranges::minmax(in_camera_frame, {}, [](const Eigen::Vector3d& e) { return e.x(); });
    EXPECT_GT(highest.x() - lowest.x(), 0.4) << "the camera's frame moves with the camera";
    EXPECT_EQ(moved_frames(without, 0, without.size()), 0) << "without a pose the camera counts as still";
}

}  // namespace
}  // namespace saccade
