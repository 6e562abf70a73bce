// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The simulated world: the trapezoidal velocity profile, the camera geometry, rendering.
#include <algorithm>
#include <cmath>
#include <iterator>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "saccade/attention/aruco_detector.hpp"
#include "sim/trapezoid.hpp"
#include "sim/world.hpp"

namespace saccade {
namespace {

TEST(TrapezoidalProfile, ReachesTheDistanceWithBoundedVelocityAndAcceleration) {
    for (const double distance : {4.0, -2.5, 0.3}) {
        const double v_max = 0.8, a_max = 0.5, dt = 1e-3;
        const TrapezoidalProfile profile(distance, v_max, a_max);
        EXPECT_NEAR(profile.position(profile.duration()), distance, 1e-12);
        EXPECT_EQ(profile.position(profile.duration() + 5), distance);
        double previous_v = 0, peak = 0;
        for (double t = dt; t < profile.duration(); t += dt) {
            const double v = (profile.position(t) - profile.position(t - dt)) / dt;
            EXPECT_LE(std::abs(v), v_max + 1e-9);
            EXPECT_LE(std::abs(v - previous_v) / dt, a_max + 1e-3);
            EXPECT_NEAR(profile.velocity(t), v, a_max * dt);
            previous_v = v;
            peak = std::max(peak, std::abs(v));
        }
        if (std::abs(distance) > v_max * v_max / a_max)
            EXPECT_NEAR(peak, v_max, 1e-6) << "cruises at v_max";
        else
            EXPECT_LT(peak, v_max) << "a triangle: v_max out of reach";
    }
}

TEST(RobotCamera, LooksAlongHeadingPlusPanWithALevelRightAxis) {
    RobotState robot{.x = 2, .y = 1, .heading = 0.5, .pan = 0.25, .tilt = 0.1};
    const CameraPose pose = robot.camera();
    EXPECT_NEAR(std::atan2(pose.forward.y, pose.forward.x), 0.75, 1e-12);
    EXPECT_NEAR(std::asin(pose.forward.z), 0.1, 1e-12);
    EXPECT_NEAR(pose.right.z, 0, 1e-12);
    EXPECT_NEAR(glm::dot(pose.right, pose.forward), 0, 1e-12);
    EXPECT_LT(pose.down.z, 0) << "image rows go down in the world";
    const glm::dvec3 p(5, -1, 2);
    const glm::dvec3 back = pose.to_world(pose.to_camera(p));
    EXPECT_NEAR(glm::length(back - p), 0, 1e-12);
}

// The robot at its start, its head turned to a point.
RobotState looking_at(const glm::dvec3& point) {
    RobotState robot;
    std::tie(robot.pan, robot.tilt) = head_angles_along(robot, point - robot.camera().centre);
    return robot;
}
RobotState looking_at(const Sign& sign) { return looking_at(sign.centre); }

TEST(SimulatedWorld, APixelNamesThePanelItsRayMeetsFirst) {
    SimulatedWorld world;
    const PinholeCamera camera;
    const cv::Point2d centre(camera.cx, camera.cy);
    for (std::size_t i = 0; i < world.signs().size(); ++i) {
        const CameraPose pose = looking_at(world.signs()[i]).camera();
        EXPECT_EQ(panel_at(world.scene_at(0), pose, camera, centre), i);
        EXPECT_EQ(world.panel_name(i), "sign " + std::to_string(world.signs()[i].marker_id));
        EXPECT_EQ(panel_at(world.scene_at(0), pose, camera, {camera.cx, camera.size.height - 1.0}), std::nullopt)
            << "below the sign: the floor";
    }
    const CameraPose at_person = looking_at(world.person_position(0)).camera();
    const std::optional<std::size_t> person = panel_at(world.scene_at(0), at_person, camera, centre);
    ASSERT_TRUE(person.has_value());
    EXPECT_EQ(world.panel_name(*person), "person");
}

TEST(SimulatedWorld, EverySignShowsItsMarkerWhereTheGeometrySaysWithItsPose) {
    SimulatedWorld world;
    const PinholeCamera camera;
    ArucoDetector detector({.dictionary = "DICT_4X4_50", .marker_length = world.marker_length(), .camera = camera});
    ASSERT_EQ(world.signs().size(), 3u);
    cv::Mat image;
    for (const Sign& sign : world.signs()) {
        const CameraPose pose = looking_at(sign).camera();
        render(world.scene_at(0), pose, camera, image);
        const auto detections = detector.detect(image);  // other signs may be in view too
        std::vector<Detection> found;
        std::copy_if(detections.begin(), detections.end(), std::back_inserter(found),
                     [&](const Detection& d) { return d.identity == sign.marker_id; });
        ASSERT_EQ(found.size(), 1u) << "sign " << sign.marker_id;
        cv::Point2d expected;
        ASSERT_TRUE(project(pose, camera, sign.centre, expected));
        EXPECT_LT(cv::norm(expected - cv::Point2d(camera.cx, camera.cy)), 1e-6) << "the head looks at the sign";
        const cv::Point2d box_centre = (found[0].box.tl() + found[0].box.br()) * 0.5;
        EXPECT_LT(cv::norm(box_centre - expected), 3.0);
        ASSERT_TRUE(found[0].position.has_value());
        const cv::Vec3d& c = *found[0].position;
        const glm::dvec3 world_position = pose.to_world({c[0], c[1], c[2]});
        const double distance = glm::length(sign.centre - pose.centre);
        // Within 6 % of the distance: the farthest marker is about 20 pixels wide, and a corner
        // off by a quarter pixel moves it by 2.5 %.
        EXPECT_LT(glm::length(world_position - sign.centre), 0.06 * distance) << "sign " << sign.marker_id << " at " << distance << " m";
    }
}

// The ArUco noise model (corner_sigma 0.5 px) against the world: from 1 to 4 m in front of each
// sign, looking a little aside, the position's error along the line of sight and across it lies
// within 3 σ of marker_position_covariance (with 0.15 px it does not). The error is
// mostly a bias that changes with the viewpoint; the model treats it as noise.
TEST(SimulatedWorld, ArucoPositionErrorsLieWithinTheirCovariance) {
    SimulatedWorld world;
    const PinholeCamera camera;
    const ArucoDetectorConfig config{.dictionary = "DICT_4X4_50", .marker_length = world.marker_length(), .camera = camera};
    ArucoDetector detector(config);
    cv::Mat image;
    for (const Sign& sign : world.signs())
        for (const double distance : {1.0, 2.0, 3.0, 4.0}) {
            RobotState robot;
            robot.x = sign.centre.x + distance * std::cos(sign.yaw);
            robot.y = sign.centre.y + distance * std::sin(sign.yaw);
            const glm::dvec3 d = sign.centre - glm::dvec3(robot.x, robot.y, robot.camera_height);
            robot.pan = std::atan2(d.y, d.x) + 0.1;
            robot.tilt = std::atan2(d.z, std::hypot(d.x, d.y));
            const CameraPose pose = robot.camera();
            render(world.scene_at(0), pose, camera, image);
            const auto found = detector.detect(image);
            const auto mine = std::find_if(found.begin(), found.end(), [&](const Detection& x) { return x.identity == sign.marker_id; });
            ASSERT_NE(mine, found.end()) << "sign " << sign.marker_id << " at " << distance << " m";
            const glm::dvec3 truth = pose.to_camera(sign.centre);
            const cv::Vec3d t(truth.x, truth.y, truth.z), error = *mine->position - t, u = cv::normalize(t);
            const double along = error.dot(u), across = cv::norm(error - along * u);
            const cv::Matx33d C = *mine->position_covariance;
            const double sigma_along = std::sqrt((u.t() * C * u)(0));
            const double sigma_across = config.corner_sigma * t[2] / camera.fx;
            EXPECT_LE(std::abs(along), 3 * sigma_along) << "sign " << sign.marker_id << " at " << distance << " m";
            EXPECT_LE(across, 3 * sigma_across) << "sign " << sign.marker_id << " at " << distance << " m";
        }
}

TEST(SimulatedWorld, RendersTheSameImageForTheSameTimeAndMovesThePerson) {
    SimulatedWorld world, twin;
    RobotState robot;
    robot.pan = std::atan2(world.person_position(1.0).y - robot.y, world.person_position(1.0).x - robot.x);
    const PinholeCamera camera;
    cv::Mat a, b, later;
    render(world.scene_at(1.0), robot.camera(), camera, a);
    render(twin.scene_at(1.0), robot.camera(), camera, b);
    EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0);
    render(world.scene_at(2.0), robot.camera(), camera, later);
    EXPECT_GT(cv::norm(a, later, cv::NORM_L1), 0) << "the person walked";
    for (double t = 0; t < 60; t += 0.5) EXPECT_LE(std::abs(world.person_position(t).y), 3.5 + 1e-9);
}

TEST(SimulatedWorld, TheSeedPlacesTheBrightSpots) {
    SimulatedWorld one({.seed = 1}), other({.seed = 2});
    const RobotState robot;
    const PinholeCamera camera;
    cv::Mat a, b;
    render(one.scene_at(0), robot.camera(), camera, a);
    render(other.scene_at(0), robot.camera(), camera, b);
    EXPECT_GT(cv::norm(a, b, cv::NORM_L1), 0);
}

}  // namespace
}  // namespace saccade
