// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <utility>

#include <glm/vec3.hpp>
#include <opencv2/core.hpp>

#include "saccade/attention/pinhole_camera.hpp"

namespace saccade {

// World frame: X forward along the room, Y to the left, Z up; metres and radians.
// The camera frame is OpenCV's: x right, y down, z forward.
struct CameraPose {
    glm::dvec3 centre;                 // optical centre in the world
    glm::dvec3 right, down, forward;   // camera axes in the world (orthonormal)
    glm::dvec3 to_camera(const glm::dvec3& world) const;   // world point → camera coordinates
    glm::dvec3 to_world(const glm::dvec3& camera) const;   // camera coordinates → world point
};

// A unicycle robot with a pan–tilt head: heading θ from +X towards +Y, pan to the left, tilt up.
struct RobotState {
    double x = 1.0, y = 0.0, heading = 0.0;
    double pan = 0.0, tilt = 0.0;
    double camera_height = 1.2;
    CameraPose camera() const;
};

// The world direction from the camera through an image point (not normalised).
glm::dvec3 direction_through(const CameraPose& pose, const PinholeCamera& camera, cv::Point2d pixel);
// (pan, tilt) of the robot's head that points the camera along a world direction; the pan is the
// bearing less the base's heading, not wrapped.
std::pair<double, double> head_angles_along(const RobotState& robot, const glm::dvec3& direction);

}  // namespace saccade
