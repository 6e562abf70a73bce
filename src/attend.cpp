#include "saccade/attend.hpp"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

std::vector<Fixation> attend(const cv::Mat& map, cv::Size input_size, int count, const FixationsConfig& config) {
    if (map.empty() || map.type() != CV_32F) throw Error("attend: a non-empty CV_32F map is expected");
    if (count < 0) throw Error("attend: the fixation count must not be negative");
    if (input_size.width <= 0 || input_size.height <= 0) throw Error("attend: the input size must be positive");
    // Map pixel x lies at x·sx of the input: a pyramid level keeps the even samples.
    const float sx = static_cast<float>(input_size.width) / map.cols;
    const float sy = static_cast<float>(input_size.height) / map.rows;
    // The IOR disk is round in the input image; in map pixels it is an ellipse when sx ≠ sy.
    const float radius = config.ior_radius * static_cast<float>(std::min(input_size.width, input_size.height));
    const cv::Size axes(std::max(0, cvRound(radius / sx)), std::max(0, cvRound(radius / sy)));

    cv::Mat remaining = map.clone();
    std::vector<Fixation> fixations;
    while (static_cast<int>(fixations.size()) < count) {
        double value = 0;
        cv::Point winner;
        cv::minMaxLoc(remaining, nullptr, &value, nullptr, &winner);
        if (!(value > 0)) break;
        fixations.push_back({{winner.x * sx, winner.y * sy}, static_cast<float>(value)});
        cv::ellipse(remaining, winner, axes, 0, 0, 360, cv::Scalar(0), cv::FILLED);
        remaining.at<float>(winner) = 0;  // also when the disk is smaller than one map pixel
    }
    return fixations;
}

}  // namespace saccade
