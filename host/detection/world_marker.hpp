// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The task frame on video: an ArUco marker fixed in the scene, whose pose in each frame gives the
// camera's, so that a target is tracked in the task frame (the main paper's 3-D task space) and
// the camera's own motion is no motion of the target, as the simulated robot's pose does.
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "detection/aruco_detector.hpp"

namespace saccade {

struct WorldMarkerConfig {
    int id = 0;                              // the marker's id in the dictionary
    std::string dictionary = "DICT_4X4_50";
    double marker_length = 0.2;              // side of the black square, metres
    // The camera counts as moved (FrameContext::view_moved) when its pose changes between two
    // sightings by more than this many metres or radians. The defaults lie above the pose noise of
    // a 0.2 m marker at 2 m with corners of 0.5 px σ (about 2 cm in depth, 0.01 rad).
    double still_translation = 0.05;
    double still_rotation = 0.03;
};

class WorldMarker {
public:
    WorldMarker(const WorldMarkerConfig& config, const PinholeCamera& camera);  // throws Error for an unknown dictionary
    // The camera's pose in the marker's frame (camera to task coordinates) in `frame`; none where
    // the marker is not seen. The marker is searched in the whole frame.
    std::optional<Eigen::Isometry3d> camera_pose(const cv::Mat& frame);

private:
    WorldMarkerConfig config_;
    ArucoDetector detector_;
};

// Whether the camera moved from `before` to `after` by more than the config's thresholds.
bool view_moved(const Eigen::Isometry3d& before, const Eigen::Isometry3d& after, const WorldMarkerConfig& config);

}  // namespace saccade
