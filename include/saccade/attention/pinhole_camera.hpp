// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <opencv2/core.hpp>

namespace saccade {

// A distortion-free pinhole camera: the simulated world renders through it and the ArUco
// detector takes its pose with it. Defaults: a 640×480 camera with a 62° horizontal field.
struct PinholeCamera {
    double fx = 525, fy = 525;      // focal lengths in pixels
    double cx = 319.5, cy = 239.5;  // principal point
    cv::Size size{640, 480};
    cv::Matx33d matrix() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
};

}  // namespace saccade
