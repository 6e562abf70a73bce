// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/props.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "saccade/attention/aruco_detector.hpp"

namespace saccade {

namespace {

cv::Mat with_alpha(const cv::Mat& bgr, const cv::Mat& mask) {
    cv::Mat bgra;
    cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
    cv::Mat alpha;
    mask.convertTo(alpha, CV_8U);
    cv::insertChannel(alpha, bgra, 3);
    return bgra;
}

}  // namespace

cv::Mat sign_texture(int marker_id, const std::string& dictionary, double marker_fraction, int side_pixels) {
    cv::Mat sign(side_pixels, side_pixels, CV_8UC3, cv::Scalar(30, 20, 210));
    const int marker_side = cvRound(side_pixels * marker_fraction);
    // The white quiet zone around the marker: wide enough that the red frame's edge, dark in
    // grey, is not taken for the marker's border when the sign is small in the image.
    const int field = std::min(side_pixels, 2 * marker_side);
    const cv::Rect field_box((side_pixels - field) / 2, (side_pixels - field) / 2, field, field);
    sign(field_box).setTo(cv::Scalar::all(255));
    cv::Mat marker;
    cv::aruco::drawMarker(aruco_dictionary(dictionary), marker_id, marker_side, marker);
    cv::cvtColor(marker, marker, cv::COLOR_GRAY2BGR);
    marker.copyTo(sign(cv::Rect((side_pixels - marker_side) / 2, (side_pixels - marker_side) / 2, marker_side, marker_side)));
    return with_alpha(sign, cv::Mat(sign.size(), CV_8U, cv::Scalar(255)));
}

cv::Mat spot_texture(int side_pixels) {
    cv::Mat mask(side_pixels, side_pixels, CV_8U, cv::Scalar(0));
    cv::circle(mask, {side_pixels / 2, side_pixels / 2}, side_pixels / 2 - 1, cv::Scalar(255), cv::FILLED);
    return with_alpha(cv::Mat(mask.size(), CV_8UC3, cv::Scalar(250, 250, 255)), mask);
}

cv::Mat person_texture(int width_pixels, int height_pixels) {
    cv::Mat body(height_pixels, width_pixels, CV_8UC3, cv::Scalar(60, 110, 40));  // a green jacket
    cv::Mat mask(body.size(), CV_8U, cv::Scalar(0));
    const int head = width_pixels / 3;
    cv::circle(mask, {width_pixels / 2, head / 2 + 2}, head / 2, cv::Scalar(255), cv::FILLED);
    cv::circle(body, {width_pixels / 2, head / 2 + 2}, head / 2, cv::Scalar(120, 160, 220), cv::FILLED);
    const cv::Rect torso(width_pixels / 8, head + 4, width_pixels * 3 / 4, height_pixels * 2 / 5);
    cv::rectangle(mask, torso, cv::Scalar(255), cv::FILLED);
    const int legs_top = torso.y + torso.height;
    cv::rectangle(mask, cv::Rect(torso.x + 4, legs_top, torso.width / 2 - 6, height_pixels - legs_top), cv::Scalar(255), cv::FILLED);
    cv::rectangle(mask, cv::Rect(torso.x + torso.width / 2 + 2, legs_top, torso.width / 2 - 6, height_pixels - legs_top),
                  cv::Scalar(255), cv::FILLED);
    body(cv::Rect(0, legs_top, width_pixels, height_pixels - legs_top)).setTo(cv::Scalar(70, 50, 40));  // dark trousers
    return with_alpha(body, mask);
}

}  // namespace saccade
