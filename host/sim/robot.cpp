// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/robot.hpp"

#include <cmath>

#include <glm/geometric.hpp>

namespace saccade {

glm::dvec3 CameraPose::to_camera(const glm::dvec3& world) const {
    const glm::dvec3 d = world - centre;
    return {glm::dot(d, right), glm::dot(d, down), glm::dot(d, forward)};
}

glm::dvec3 CameraPose::to_world(const glm::dvec3& camera) const {
    return centre + camera.x * right + camera.y * down + camera.z * forward;
}

CameraPose RobotState::camera() const {
    const double yaw = heading + pan;
    const glm::dvec3 forward(std::cos(yaw) * std::cos(tilt), std::sin(yaw) * std::cos(tilt), std::sin(tilt));
    const glm::dvec3 right(std::sin(yaw), -std::cos(yaw), 0.0);  // stays level: the head only pans and tilts
    return {{x, y, camera_height}, right, glm::cross(forward, right), forward};
}

glm::dvec3 direction_through(const CameraPose& pose, const PinholeCamera& camera, cv::Point2d pixel) {
    return pose.to_world({(pixel.x - camera.cx) / camera.fx, (pixel.y - camera.cy) / camera.fy, 1.0}) - pose.centre;
}

std::pair<double, double> head_angles_along(const RobotState& robot, const glm::dvec3& d) {
    return {std::atan2(d.y, d.x) - robot.heading, std::atan2(d.z, std::hypot(d.x, d.y))};
}

}  // namespace saccade
