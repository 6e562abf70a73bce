#pragma once
#include <optional>
#include <vector>

#include <opencv2/aruco.hpp>

#include "detector.hpp"

namespace saccade {

// A pinhole camera without distortion (the simulated camera; calibrate and undistort a real one
// first): focal lengths and principal point in pixels.
struct CameraIntrinsics {
    double fx = 0, fy = 0, cx = 0, cy = 0;
};

struct ArucoOptions {
    int dictionary = cv::aruco::DICT_4X4_50;  // cv::aruco::PREDEFINED_DICTIONARY_NAME
    double marker_length = 0.1;               // side of the printed marker's black square, metres
};

// Finds one ArUco marker, the target's, by its id. Markers tell apart targets that look alike
// to the saliency model (the paper's signs). With camera intrinsics the detection carries the
// marker centre's 3-D position (cv::solvePnP on the four corners, IPPE for squares).
class ArucoDetector : public Detector {
public:
    // Throws saccade::Error for a negative id, an unknown dictionary or a marker length ≤ 0.
    ArucoDetector(int marker_id, const ArucoOptions& options = {},
                  std::optional<CameraIntrinsics> camera = std::nullopt);
    std::optional<Detection> detect(const cv::Mat& image, cv::Rect region) override;

private:
    int id_;
    double length_;
    std::optional<CameraIntrinsics> camera_;
    cv::Ptr<cv::aruco::Dictionary> dictionary_;
    cv::Ptr<cv::aruco::DetectorParameters> parameters_;
    cv::Mat gray_;
    std::vector<std::vector<cv::Point2f>> corners_;
    std::vector<int> ids_;
};

}  // namespace saccade
