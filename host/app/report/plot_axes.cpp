// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/report/plot_axes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgproc.hpp>

namespace saccade {

namespace {

// Where `value` lies between lo and hi, 0 … 1, clamped.
double fraction(double value, double lo, double hi, bool logarithmic) {
    value = std::clamp(value, lo, hi);
    if (logarithmic) return std::log(value / lo) / std::log(hi / lo);
    return (value - lo) / (hi - lo);
}

}  // namespace

int PlotAxes::x(double value) const { return area.x + cvRound(area.width * fraction(value, x_min, x_max, log_x)); }

int PlotAxes::y(double value) const {
    return area.y + area.height - cvRound(area.height * fraction(value, y_min, y_max, log_y));
}

void draw_text(cv::Mat& image, const std::string& text, cv::Point at, double scale, const cv::Scalar& colour) {
    cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

void draw_y_labels(cv::Mat& image, const PlotAxes& axes, const std::vector<double>& values, const char* format) {
    char label[48];
    for (double value : values) {
        std::snprintf(label, sizeof label, format, value);
        draw_text(image, label, {axes.area.x - 54, axes.y(value) + 4}, 0.4);
    }
}

void draw_legend_entry(cv::Mat& image, cv::Point at, const cv::Scalar& colour, const std::string& label) {
    cv::rectangle(image, cv::Rect(at.x, at.y - 10, 14, 12), colour, cv::FILLED);
    draw_text(image, label, {at.x + 18, at.y});
}

}  // namespace saccade
