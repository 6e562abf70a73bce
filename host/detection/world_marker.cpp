// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "detection/world_marker.hpp"

#include <opencv2/calib3d.hpp>

namespace saccade {

WorldMarker::WorldMarker(const WorldMarkerConfig& config, const PinholeCamera& camera)
    : config_(config), detector_({config.dictionary, config.marker_length, camera}) {}

std::optional<Eigen::Isometry3d> WorldMarker::camera_pose(const cv::Mat& frame) {
    for (const Detection& d : detector_.detect(frame)) {
        if (d.identity != config_.id || !d.position || !d.rotation) continue;
        cv::Matx33d R;
        cv::Rodrigues(*d.rotation, R);
        // The marker's pose in the camera (marker to camera coordinates), inverted.
        Eigen::Isometry3d marker_to_camera = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) marker_to_camera.linear()(r, c) = R(r, c);
            marker_to_camera.translation()(r) = (*d.position)[r];
        }
        return marker_to_camera.inverse();
    }
    return std::nullopt;
}

bool view_moved(const Eigen::Isometry3d& before, const Eigen::Isometry3d& after, const WorldMarkerConfig& config) {
    const Eigen::Isometry3d change = before.inverse() * after;
    return change.translation().norm() > config.still_translation ||
           Eigen::AngleAxisd(change.linear()).angle() > config.still_rotation;
}

}  // namespace saccade
