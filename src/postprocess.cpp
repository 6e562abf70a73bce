// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/postprocess.hpp"

#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

namespace {

void check_fraction(const char* name, double value) {
    if (!(std::isfinite(value) && value >= 0 && value <= 1))
        throw Error(std::string(name) + " = " + std::to_string(value) + " is out of range: allowed 0 <= " + name + " <= 1");
}

}  // namespace

void validate(const Postprocess& steps) {
    check_fraction("blur", steps.blur);
    check_fraction("center_bias", steps.center_bias);
}

cv::Mat center_bias_prior(cv::Size size) {
    // Per axis, then the outer product: the 2-D Gaussian is separable.
    auto axis = [](int n) {
        cv::Mat g(1, n, CV_32F);
        const double centre = 0.5 * (n - 1), sigma = 0.25 * n;
        for (int i = 0; i < n; ++i) g.at<float>(i) = static_cast<float>(std::exp(-0.5 * std::pow((i - centre) / sigma, 2)));
        return g;
    };
    return axis(size.height).t() * axis(size.width);
}

cv::Mat postprocess(const cv::Mat& map, const Postprocess& steps) {
    validate(steps);
    if (map.empty() || map.channels() != 1) throw Error("postprocess: a non-empty one-channel map is expected");
    cv::Mat out;
    map.convertTo(out, CV_32F);
    if (steps.blur > 0) cv::GaussianBlur(out, out, {0, 0}, steps.blur * out.cols, 0, cv::BORDER_REFLECT_101);
    if (steps.center_bias > 0) {
        double peak = 0;
        cv::minMaxLoc(out, nullptr, &peak);
        const double w = steps.center_bias;
        // (1 − W)·map/max + W·G; a map without a positive value contributes nothing.
        out = (peak > 0 ? (1 - w) / peak : 0.0) * out + w * center_bias_prior(out.size());
    }
    return out;
}

cv::Mat to_input_size(const cv::Mat& map, const Maps& maps) {
    if (map.empty() || map.channels() != 1) throw Error("to_input_size: a non-empty one-channel map is expected");
    // Maps::to_map is affine: its values at three points give the matrix that warpAffine takes.
    const cv::Point2f origin = maps.to_map({0, 0}), dx = maps.to_map({1, 0}) - origin, dy = maps.to_map({0, 1}) - origin;
    const cv::Matx23f input_to_map(dx.x, dy.x, origin.x, dx.y, dy.y, origin.y);
    cv::Mat source, out;
    map.convertTo(source, CV_32F);
    cv::warpAffine(source, out, input_to_map, maps.input_size, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
    return out;
}

}  // namespace saccade
