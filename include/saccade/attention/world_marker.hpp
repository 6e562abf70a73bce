// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The task frame on video: an ArUco marker fixed in the scene, whose pose in each frame gives the
// camera's, so that a target is tracked in the task frame (the main paper's 3-D task space) and
// the camera's own motion is no motion of the target, as the simulated robot's pose does.
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "saccade/attention/aruco_detector.hpp"

namespace saccade {

struct WorldMarkerConfig {
    int id = 0;                              // the marker's id in the dictionary
    std::string dictionary = "DICT_4X4_50";
    double marker_length = 0.2;              // side of the black square, metres
    // The camera counts as moved (FrameContext::view_moved) where a side of the marker's box in
    // the image moved by more than this many pixels since the view last counted as moved. The
    // image, not the pose: the corners are found to a fraction of a pixel, while a single
    // square's pose is weak in its orientation (the planar pose ambiguity), which the distance
    // to the camera turns into a jitter of its position far larger than a small move.
    double still_pixels = 2.0;
};

// Where the world marker is seen: the camera's pose in its frame (camera to task coordinates),
// and its box in the image.
struct WorldMarkerSighting {
    Eigen::Isometry3d camera_pose;
    cv::Rect box;
};

class WorldMarker {
public:
    WorldMarker(const WorldMarkerConfig& config, const PinholeCamera& camera);  // throws Error for an unknown dictionary
    // The marker in `frame`, searched in the whole frame; none where it is not seen.
    std::optional<WorldMarkerSighting> locate(const cv::Mat& frame);

private:
    WorldMarkerConfig config_;
    ArucoDetector detector_;
};

// Whether a side of the marker's box moved by more than still_pixels from `before` to `after`.
bool view_moved(const cv::Rect& before, const cv::Rect& after, double still_pixels);

}  // namespace saccade
