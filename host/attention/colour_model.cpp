// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/colour_model.hpp"

#include <array>
#include <string>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"
#include "saccade/fovea.hpp"

namespace saccade {

namespace {

constexpr std::array<int, 3> bins{8, 16, 16};  // wb, rg, by: Swain and Ballard's
// Each axis' range with its largest value inside: wb 0 … 765, rg −255 … 255, by −510 … 510.
constexpr std::array<float, 2> wb_range{0, 766}, rg_range{-255, 256}, by_range{-510, 511};
const std::array<const float*, 3> ranges{wb_range.data(), rg_range.data(), by_range.data()};
constexpr std::array<int, 3> channels{0, 1, 2};

void check_bgr8(const cv::Mat& image, const char* what) {
    if (image.empty() || image.type() != CV_8UC3)
        throw Error(std::string("ColourModel: the ") + what + " must be a BGR8 image, got " +
                    (image.empty() ? std::string("an empty one") : cv::typeToString(image.type())));
}

// (wb, rg, by) per pixel of a BGR8 image, CV_32FC3.
cv::Mat opponent(const cv::Mat& bgr) {
    const cv::Matx33f axes(1, 1, 1,     // wb = b + g + r
                           0, -1, 1,    // rg = r − g
                           2, -1, -1);  // by = 2b − r − g
    cv::Mat converted, out;
    bgr.convertTo(converted, CV_32FC3);
    cv::transform(converted, out, axes);
    return out;
}

cv::Mat histogram(const cv::Mat& opponent_image, const cv::Mat& mask) {
    cv::Mat h;
    cv::calcHist(&opponent_image, 1, channels.data(), mask, h, 3, bins.data(), const_cast<const float**>(ranges.data()));
    return h;
}

}  // namespace

ColourModel::ColourModel(const cv::Mat& view, const cv::Rect& object) {
    check_bgr8(view, "view");
    const cv::Rect inside = object & cv::Rect({}, view.size());
    if (inside.empty()) throw Error("ColourModel: the object's box has no pixel in the view");
    cv::Mat mask(view.size(), CV_8U, cv::Scalar(0));
    mask(inside).setTo(255);
    histogram_ = histogram(opponent(view), mask);
}

cv::Mat ColourModel::likelihood(const cv::Mat& frame, int size) const {
    check_bgr8(frame, "frame");
    if (size < 1 || frame.cols < size || frame.rows < size)
        throw Error("ColourModel: a " + std::to_string(frame.cols) + "×" + std::to_string(frame.rows) + " frame has no " +
                    std::to_string(size) + "×" + std::to_string(size) + " regions");
    const cv::Mat axes = opponent(frame);
    const cv::Mat in_frame = histogram(axes, cv::Mat());
    cv::Mat ratio;
    cv::divide(histogram_, in_frame, ratio);
    ratio = cv::min(ratio, 1.0);
    ratio.setTo(0, in_frame == 0);  // no pixel of the frame has the colour: nothing to weigh
    cv::Mat per_pixel;
    cv::calcBackProject(&axes, 1, channels.data(), ratio, per_pixel, const_cast<const float**>(ranges.data()));
    cv::Mat regions(size, size, CV_32F);
    const cv::Rect whole({}, frame.size());
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) regions.at<float>(y, x) = static_cast<float>(cv::mean(per_pixel(cell_rect(whole, size, {x, y})))[0]);
    return regions;
}

}  // namespace saccade
