// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/foa.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {
namespace {

struct Side {
    int start, length;
};

// One axis of an FOA box, in input pixels: the extent [lo, hi) grown by the margin on both
// ends, its length bounded to [min_side, max_side] and the input's `limit`, centred on the
// extent, or on the peak where max_side cuts it (the most salient part is what a detector
// should see), and shifted to lie inside [0, limit).
Side fit_side(double lo, double hi, double peak, int limit, const FoaConfig& config, int max_side) {
    const double grown = (hi - lo) * (1 + 2 * double(config.margin));
    const int length = std::min(limit, std::clamp(static_cast<int>(std::lround(grown)), config.min_side, max_side));
    const double centre = grown > length ? peak : (lo + hi) / 2;
    return {std::clamp(static_cast<int>(std::lround(centre - length / 2.0)), 0, limit - length), length};
}

// The map pixels whose input positions (i · scale) lie in [start, start + length).
Side to_map(Side side, double scale) {
    const int first = static_cast<int>(std::ceil(side.start / scale));
    const int end = static_cast<int>(std::ceil((side.start + side.length) / scale));
    return {first, end - first};
}

}  // namespace

std::optional<FoaRegion> FoaSelector::next(const cv::Mat& map, cv::Size input_size) {
    if (map.empty() || map.type() != CV_32F) throw Error("FOA selection: a non-empty CV_32F map is expected");
    if (input_size.width <= 0 || input_size.height <= 0) throw Error("FOA selection: the input size must be positive");
    if (inhibition_.size() != map.size()) {
        inhibition_.create(map.size(), CV_32F);
        inhibition_.setTo(0);
        fill_mask_.create(map.rows + 2, map.cols + 2, CV_8U);
    }
    cv::subtract(cv::Scalar(1), inhibition_, weighed_);
    cv::multiply(map, weighed_, weighed_);

    double value = 0;
    cv::Point peak;
    cv::minMaxLoc(weighed_, nullptr, &value, nullptr, &peak);
    if (!(value > 0)) return std::nullopt;

    // The connected area (8-neighbours) of values in [fraction · peak, peak]: its bounding box.
    fill_mask_.setTo(0);
    cv::Rect area;
    cv::floodFill(weighed_, fill_mask_, peak, cv::Scalar(), &area, cv::Scalar((1 - config_.fraction) * value),
                  cv::Scalar(0), 8 | cv::FLOODFILL_FIXED_RANGE | cv::FLOODFILL_MASK_ONLY | (1 << 8));

    // Map pixel i lies at input i · scale (as in attend()) and stands for the cell of one scale
    // around it.
    const double sx = double(input_size.width) / map.cols, sy = double(input_size.height) / map.rows;
    const cv::Point2f peak_input(float(peak.x * sx), float(peak.y * sy));
    const Side x = fit_side((area.x - 0.5) * sx, (area.x + area.width - 0.5) * sx, peak_input.x, input_size.width, config_, config_.max_side);
    const Side y = fit_side((area.y - 0.5) * sy, (area.y + area.height - 0.5) * sy, peak_input.y, input_size.height, config_, config_.max_side);
    const cv::Rect box(x.start, y.start, x.length, y.length);

    const Side mx = to_map(x, sx), my = to_map(y, sy);
    inhibition_(cv::Rect(mx.start, my.start, mx.length, my.length) & cv::Rect(0, 0, map.cols, map.rows)).setTo(1);
    inhibition_.at<float>(peak) = 1;  // also where rounding left the peak's pixel out of the box
    return FoaRegion{box, peak_input, static_cast<float>(value)};
}

cv::Rect top_down_foa(const cv::Rect& target, cv::Size input_size, const FoaConfig& config) {
    if (input_size.width <= 0 || input_size.height <= 0) throw Error("FOA selection: the input size must be positive");
    // No max_side: a near target fills the view, and the FOA must hold all of it.
    const int unbounded = std::max(input_size.width, input_size.height);
    const double cx = target.x + target.width / 2.0, cy = target.y + target.height / 2.0;
    const Side x = fit_side(target.x, target.x + target.width, cx, input_size.width, config, unbounded);
    const Side y = fit_side(target.y, target.y + target.height, cy, input_size.height, config, unbounded);
    return {x.start, y.start, x.length, y.length};
}

void FoaSelector::decay() {
    if (!inhibition_.empty()) inhibition_ *= config_.ior_decay;
}

void FoaSelector::view_moved() {
    if (!inhibition_.empty()) inhibition_.setTo(0);
}

}  // namespace saccade
