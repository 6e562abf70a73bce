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

#include "detection/world_marker.hpp"
#include "program_fixture.hpp"
#include "world/props.hpp"
#include "world/scene.hpp"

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
    const auto left = marker.camera_pose(world.view(world.robot(0.3)));
    const auto right = marker.camera_pose(world.view(world.robot(-0.3)));
    ASSERT_TRUE(left && right);
    // The camera's centre is at the camera's distance from the marker, and 0.6 m to its right
    // (the marker's x) when it is 0.6 m further along world −Y.
    const glm::dvec3 centre = world.robot(0.3).camera().centre;
    EXPECT_NEAR(left->translation().norm(), glm::length(centre - world.world_marker), 0.03);
    EXPECT_NEAR(right->translation().x() - left->translation().x(), 0.6, 0.03);
    EXPECT_NEAR(right->translation().y() - left->translation().y(), 0.0, 0.03);
    EXPECT_FALSE(marker.camera_pose(world.view(world.robot(0.0, std::numbers::pi)))) << "looking away from the marker";
    WorldMarker other({.id = 5, .marker_length = MarkerScene::world_marker_length}, PinholeCamera{});
    EXPECT_FALSE(other.camera_pose(world.view(world.robot(0.3)))) << "marker 5 is not in the scene";
}

TEST(WorldMarker, ViewMovedBeyondEitherThreshold) {
    const WorldMarkerConfig config{.still_translation = 0.05, .still_rotation = 0.03};
    const Eigen::Isometry3d still = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d shifted = still, turned = still;
    shifted.translation() = Eigen::Vector3d(0.03, 0.0, 0.0);
    turned.linear() = Eigen::AngleAxisd(0.02, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_FALSE(view_moved(still, shifted, config));
    EXPECT_FALSE(view_moved(still, turned, config));
    shifted.translation() = Eigen::Vector3d(0.0, 0.06, 0.0);
    turned.linear() = Eigen::AngleAxisd(0.04, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    EXPECT_TRUE(view_moved(still, shifted, config));
    EXPECT_TRUE(view_moved(still, turned, config));
    EXPECT_TRUE(view_moved(shifted, still, config)) << "back again is a move too";
}

class WorldMarkerRun : public ProgramFixture {
protected:
    // 40 frames while the camera slides 0.8 m along world −Y.
    void render_frames() const {
        const MarkerScene world;
        fs::create_directories(temp("frames"));
        for (int i = 0; i < 40; ++i)
            cv::imwrite((temp("frames") / cv::format("%03d.png", i)).string(), world.view(world.robot(0.4 - 0.02 * i)));
    }
    // `saccade run` over the frames with the target task, with or without the world marker: the
    // target's estimates in the timeline.
    std::vector<Eigen::Vector3d> estimates(bool with_world_marker) const {
        const fs::path task = temp("task.yaml"), folder = temp(with_world_marker ? "with" : "without");
        std::ofstream(task) << "targets:\n  - {name: target, detector: aruco, identity: 1, marker_length: 0.2}\n"
                               "camera: {fx: 525, fy: 525, cx: 319.5, cy: 239.5}\n"
                               "foa: {map: saliency, margin: 0.75}\n"
                            << (with_world_marker ? "world_marker: {id: 0, marker_length: 0.4}\n" : "");
        const ProgramResult result =
            run("run --quiet --input " + quoted(temp("frames")) + " --task " + quoted(task) + " --out " + quoted(folder));
        EXPECT_EQ(result.status, 0) << result.err;
        std::vector<Eigen::Vector3d> found;
        for (const json& line : json_lines(read_text(folder / "timeline.jsonl")))
            if (!line["estimate"].is_null()) found.emplace_back(line["estimate"][0], line["estimate"][1], line["estimate"][2]);
        return found;
    }
};

// The target stands still; the camera moves. In the world marker's frame its estimate stays where
// it is (within 5 cm while the camera slides 0.8 m); in the camera's it slides with the camera.
TEST_F(WorldMarkerRun, TracksTheTargetInTheMarkersFrameWhileTheCameraMoves) {
    render_frames();
    const auto in_marker_frame = estimates(true);
    ASSERT_GE(in_marker_frame.size(), 20u) << "frames with a track";
    const Eigen::Vector3d truth = MarkerScene().target_in_marker_frame();
    for (const Eigen::Vector3d& e : in_marker_frame) EXPECT_LT((e - truth).norm(), 0.05) << e.transpose();

    const auto in_camera_frame = estimates(false);
    ASSERT_GE(in_camera_frame.size(), 20u);
    const auto [lowest, highest] = std::ranges::minmax(in_camera_frame, {}, [](const Eigen::Vector3d& e) { return e.x(); });
    EXPECT_GT(highest.x() - lowest.x(), 0.4) << "the camera's frame moves with the camera";
}

}  // namespace
}  // namespace saccade
