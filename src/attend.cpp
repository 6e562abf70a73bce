// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attend.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

namespace {

// Winner-take-all on `map`, whose pixel p lies at to_input(p) of the input and whose pixels are
// `stride` input pixels apart.
template <class ToInput>
std::vector<Fixation> winner_take_all(const cv::Mat& map, cv::Size input_size, cv::Point2f stride, int count,
                                      const FixationsConfig& config, const ToInput& to_input) {
    if (map.empty() || map.type() != CV_32F) throw Error("attend: a non-empty CV_32F map is expected");
    if (count < 0) throw Error("attend: the fixation count must not be negative");
    if (input_size.width <= 0 || input_size.height <= 0) throw Error("attend: the input size must be positive");
    // The IOR disk is round in the input image; in map pixels it is an ellipse when the strides differ.
    const float radius = config.ior_radius * static_cast<float>(std::min(input_size.width, input_size.height));
    const cv::Size axes(std::max(0, cvRound(radius / stride.x)), std::max(0, cvRound(radius / stride.y)));

    cv::Mat remaining = map.clone();
    std::vector<Fixation> fixations;
    while (static_cast<int>(fixations.size()) < count) {
        double value = 0;
        cv::Point winner;
        cv::minMaxLoc(remaining, nullptr, &value, nullptr, &winner);
        if (!(value > 0)) break;
        fixations.push_back({to_input(winner), static_cast<float>(value)});
        cv::ellipse(remaining, winner, axes, 0, 0, 360, cv::Scalar(0), cv::FILLED);
        remaining.at<float>(winner) = 0;  // also when the disk is smaller than one map pixel
    }
    return fixations;
}

}  // namespace

std::vector<Fixation> attend(const cv::Mat& map, cv::Size input_size, int count, const FixationsConfig& config) {
    // Map pixel x lies at x·sx of the input.
    const cv::Point2f stride(static_cast<float>(input_size.width) / static_cast<float>(std::max(map.cols, 1)),
                             static_cast<float>(input_size.height) / static_cast<float>(std::max(map.rows, 1)));
    return winner_take_all(map, input_size, stride, count, config,
                           [&](cv::Point p) { return cv::Point2f(p.x * stride.x, p.y * stride.y); });
}

std::vector<Fixation> attend(const Maps& maps, const cv::Mat& map, int count, const FixationsConfig& config) {
    const cv::Point2f stride = maps.to_input({1, 1}) - maps.to_input({0, 0});
    return winner_take_all(map, maps.input_size, stride, count, config, [&](cv::Point p) { return maps.to_input(p); });
}

}  // namespace saccade
