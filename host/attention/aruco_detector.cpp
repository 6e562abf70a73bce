// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/aruco_detector.hpp"

#include <array>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

cv::Ptr<cv::aruco::Dictionary> aruco_dictionary(const std::string& name) {
    using enum cv::aruco::PREDEFINED_DICTIONARY_NAME;
    static const std::array<std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME>, 8> names{{
        {"DICT_4X4_50", DICT_4X4_50},
        {"DICT_4X4_100", DICT_4X4_100},
        {"DICT_5X5_50", DICT_5X5_50},
        {"DICT_5X5_100", DICT_5X5_100},
        {"DICT_6X6_50", DICT_6X6_50},
        {"DICT_6X6_250", DICT_6X6_250},
        {"DICT_7X7_50", DICT_7X7_50},
        {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL},
    }};
    for (const auto& [known, id] : names)
        if (name == known) return cv::aruco::getPredefinedDictionary(id);
    std::string allowed;
    for (const auto& entry : names) allowed += std::string(allowed.empty() ? "" : ", ") + entry.first;
    throw Error("unknown ArUco dictionary '" + name + "': one of " + allowed + " expected");
}

bool same_marker(const std::string& dictionary_a, int a, const std::string& dictionary_b, int b) {
    const cv::Ptr<cv::aruco::Dictionary> da = aruco_dictionary(dictionary_a), db = aruco_dictionary(dictionary_b);
    return da->markerSize == db->markerSize && cv::norm(da->bytesList.row(a), db->bytesList.row(b), cv::NORM_INF) == 0;
}

cv::Matx33d marker_position_covariance(const cv::Vec3d& p, double corner_sigma, const PinholeCamera& camera,
                                       double marker_length) {
    const double z = p[2], f = 0.5 * (camera.fx + camera.fy);
    const double across = corner_sigma * z / f, along = corner_sigma * z * z / (f * marker_length);
    const cv::Vec3d u = cv::normalize(p);  // the line of sight
    return across * across * cv::Matx33d::eye() + (along * along - across * across) * (u * u.t());
}

ArucoDetector::ArucoDetector(const ArucoDetectorConfig& config)
    : config_(config), dictionary_(aruco_dictionary(config.dictionary)), parameters_(cv::aruco::DetectorParameters::create()) {
    if (!(config.marker_length > 0)) throw Error("ArUco marker_length must be > 0 metres");
    if (!(config.corner_sigma > 0)) throw Error("ArUco corner_sigma must be > 0 pixels");
    // Sub-pixel corners: the pose of a distant marker rests on a few pixels. A small window, so
    // that the corner of a marker 20 pixels wide is not pulled towards its inner cells.
    parameters_->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    parameters_->cornerRefinementWinSize = 2;
}

std::vector<Detection> ArucoDetector::detect(const cv::Mat& image, cv::Rect region) {
    region = clip_to_image(image, region);
    if (region.empty()) return {};
    grey_crop(image, region, grey_);
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(grey_, dictionary_, corners, ids, parameters_);
    if (ids.empty()) return {};
    for (auto& quad : corners)
        for (auto& p : quad) p += cv::Point2f(static_cast<float>(region.x), static_cast<float>(region.y));
    std::vector<cv::Vec3d> rotations, translations;
    if (config_.camera)
        cv::aruco::estimatePoseSingleMarkers(corners, static_cast<float>(config_.marker_length), config_.camera->matrix(),
                                             cv::noArray(), rotations, translations);
    std::vector<Detection> detections;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        detections.push_back({ids[i], cv::boundingRect(corners[i]), 1.0, std::nullopt});
        if (!config_.camera) continue;
        detections.back().position = translations[i];
        detections.back().rotation = rotations[i];
        detections.back().position_covariance =
            marker_position_covariance(translations[i], config_.corner_sigma, *config_.camera, config_.marker_length);
    }
    sort_surest_first(detections);
    return detections;
}

}  // namespace saccade
