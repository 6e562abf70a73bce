// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <glm/vec3.hpp>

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

}  // namespace saccade
