// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <optional>
#include <string>

#include <opencv2/aruco.hpp>

#include "saccade/attention/detector.hpp"
#include "saccade/attention/pinhole_camera.hpp"

namespace saccade {

struct ArucoDetectorConfig {
    std::string dictionary = "DICT_4X4_50";  // an OpenCV predefined ArUco dictionary
    double marker_length = 0.2;              // side of the black square, metres
    std::optional<PinholeCamera> camera;     // for the 3-D pose (no lens distortion); without it, no position
    // σ of a corner, pixels, which gives the position's covariance. In the simulated world the
    // positions' error against its geometry lies within 3 σ of it (a test asserts it), mostly a
    // bias that changes with the viewpoint.
    double corner_sigma = 0.5;
};

// The covariance of a marker centre at camera coordinates p from corners of σ pixels: across the
// line of sight σ·z/f, along it σ·z²/(f·side) (the depth comes from the marker's apparent size,
// f·side/z pixels).
cv::Matx33d marker_position_covariance(const cv::Vec3d& p, double corner_sigma, const PinholeCamera& camera,
                                       double marker_length);

// ArUco markers: the identity is the marker id, the position (given a camera) the marker centre
// in camera coordinates from its pose, with its covariance.
class ArucoDetector final : public Detector {
public:
    explicit ArucoDetector(const ArucoDetectorConfig& config);  // throws Error for an unknown dictionary
    using Detector::detect;
    std::vector<Detection> detect(const cv::Mat& image, cv::Rect region) override;

private:
    ArucoDetectorConfig config_;
    cv::Ptr<cv::aruco::Dictionary> dictionary_;
    cv::Ptr<cv::aruco::DetectorParameters> parameters_;
    cv::Mat grey_;
};

// The OpenCV dictionary of that name ("DICT_4X4_50", "DICT_6X6_250", …); throws Error if unknown.
cv::Ptr<cv::aruco::Dictionary> aruco_dictionary(const std::string& name);

// Whether marker a of one dictionary and marker b of another are one pattern: a dictionary can
// begin another (DICT_4X4_50 is DICT_4X4_100's first 50). Both ids must be in their dictionaries.
bool same_marker(const std::string& dictionary_a, int a, const std::string& dictionary_b, int b);

}  // namespace saccade
