// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Detection of task targets in a region of an image: the FOA in the attention loop, or the whole
// image for comparison.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace saccade {

struct Detection {
    int identity = 0;                   // which target: the cascade's configured id, the marker id
    cv::Rect box;                       // in image pixels
    double score = 0;                   // the detector's confidence; larger is surer
    std::optional<cv::Vec3d> position;  // camera coordinates in metres, where the detector knows depth
    // The covariance of `position` (m²) where the detector models its own error.
    std::optional<cv::Matx33d> position_covariance;
    // Its orientation in camera coordinates as a rotation vector (Rodrigues), where the detector
    // knows it: ArUco's marker frame, x to the marker's right, y up, z out of its face.
    std::optional<cv::Vec3d> rotation;
};

class Detector {
public:
    virtual ~Detector() = default;
    // Searches `region` (clipped to the image) of a BGR or grey image; boxes come back in image
    // coordinates, surest first (sort_surest_first). An empty region gives no detections.
    virtual std::vector<Detection> detect(const cv::Mat& image, cv::Rect region) = 0;
    std::vector<Detection> detect(const cv::Mat& image) { return detect(image, {0, 0, image.cols, image.rows}); }
};

// Orders detections by score, largest first, and equal scores by their boxes (top to bottom, left
// to right, then size): the order does not depend on the order in which a detector's threads
// found them (OpenCV's cascade collects its windows from parallel stripes).
void sort_surest_first(std::vector<Detection>& detections);

// The region as a grey crop for the detectors, and the region actually used (clipped).
cv::Rect clip_to_image(const cv::Mat& image, cv::Rect region);
void grey_crop(const cv::Mat& image, cv::Rect region, cv::Mat& grey);

}  // namespace saccade
