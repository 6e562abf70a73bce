// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/world_marker.hpp"

#include <cstdlib>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace saccade {

WorldMarker::WorldMarker(const WorldMarkerConfig& config, const PinholeCamera& camera)
    : config_(config), detector_({config.dictionary, config.marker_length, camera}) {}

std::optional<WorldMarkerSighting> WorldMarker::locate(const cv::Mat& frame) {
    for (const Detection& d : detector_.detect(frame)) {
        if (d.identity != config_.id || !d.position || !d.rotation) continue;
        cv::Matx33d R;
        cv::Rodrigues(*d.rotation, R);
        // The marker's pose in the camera (marker to camera coordinates), inverted.
        Eigen::Matrix3d rotation;
        Eigen::Vector3d translation;
        cv::cv2eigen(R, rotation);
        cv::cv2eigen(cv::Matx31d(*d.position), translation);
        Eigen::Isometry3d marker_to_camera = Eigen::Isometry3d::Identity();
        marker_to_camera.linear() = rotation;
        marker_to_camera.translation() = translation;
        return WorldMarkerSighting{marker_to_camera.inverse(), d.box};
    }
    return std::nullopt;
}

bool view_moved(const cv::Rect& before, const cv::Rect& after, double still_pixels) {
    return std::abs(after.x - before.x) > still_pixels || std::abs(after.y - before.y) > still_pixels ||
           std::abs(after.br().x - before.br().x) > still_pixels || std::abs(after.br().y - before.br().y) > still_pixels;
}

}  // namespace saccade
