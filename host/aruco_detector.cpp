#include "aruco_detector.hpp"

#include <array>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

ArucoDetector::ArucoDetector(int marker_id, const ArucoOptions& options, std::optional<CameraIntrinsics> camera)
    : id_(marker_id), length_(options.marker_length), camera_(camera), parameters_(cv::aruco::DetectorParameters::create()) {
    if (options.dictionary < cv::aruco::DICT_4X4_50 || options.dictionary > cv::aruco::DICT_APRILTAG_36h11)
        throw Error("ArUco detector: unknown dictionary " + std::to_string(options.dictionary));
    dictionary_ = cv::aruco::getPredefinedDictionary(options.dictionary);
    if (marker_id < 0 || marker_id >= dictionary_->bytesList.rows)
        throw Error("ArUco detector: marker id " + std::to_string(marker_id) + " is not in the dictionary (0 … " +
                    std::to_string(dictionary_->bytesList.rows - 1) + ")");
    if (!(length_ > 0)) throw Error("ArUco detector: the marker length must be > 0");
}

std::optional<Detection> ArucoDetector::detect(const cv::Mat& image, cv::Rect region) {
    if (image.empty() || image.type() != CV_8UC3) throw Error("ArUco detector: a BGR8 image is expected");
    region &= cv::Rect(0, 0, image.cols, image.rows);
    if (region.empty()) return std::nullopt;
    cv::cvtColor(image(region), gray_, cv::COLOR_BGR2GRAY);
    cv::aruco::detectMarkers(gray_, dictionary_, corners_, ids_, parameters_);
    for (std::size_t i = 0; i < ids_.size(); ++i) {
        if (ids_[i] != id_) continue;
        std::vector<cv::Point2f>& corners = corners_[i];
        for (cv::Point2f& corner : corners) corner += cv::Point2f(region.tl());
        Detection detection{cv::boundingRect(corners), std::nullopt};
        if (camera_) {
            // The marker's corners in its own frame, in ArUco's order (clockwise from top left),
            // as SOLVEPNP_IPPE_SQUARE expects them.
            const double h = length_ / 2;
            const std::array<cv::Point3d, 4> square{{{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}}};
            const cv::Matx33d K(camera_->fx, 0, camera_->cx, 0, camera_->fy, camera_->cy, 0, 0, 1);
            cv::Vec3d rvec, tvec;
            cv::solvePnP(square, corners, K, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
            detection.position = tvec;
        }
        return detection;
    }
    return std::nullopt;
}

}  // namespace saccade
