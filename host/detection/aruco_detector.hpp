#pragma once
#include <optional>
#include <string>

#include <opencv2/aruco.hpp>

#include "detection/detector.hpp"
#include "pinhole_camera.hpp"

namespace saccade {

struct ArucoDetectorConfig {
    std::string dictionary = "DICT_4X4_50";  // an OpenCV predefined ArUco dictionary
    double marker_length = 0.2;              // side of the black square, metres
    std::optional<PinholeCamera> camera;     // for the 3-D pose (no lens distortion); without it, no position
};

// ArUco markers: the identity is the marker id, the position (given a camera) the marker centre
// in camera coordinates from its pose.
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

}  // namespace saccade
