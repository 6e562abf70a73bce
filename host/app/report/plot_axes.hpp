// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the report's plots share: a data area in the image with the value ranges it shows, the
// mapping of values to pixels (linear, or logarithmic for times that span decades), text, value
// labels beside the vertical axis and legend entries.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace saccade {

struct PlotAxes {
    cv::Rect area;  // the data area, in image pixels
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    bool log_x = false, log_y = false;  // logarithmic: the ranges must be positive

    int x(double value) const;  // values outside the range are clamped to it
    int y(double value) const;
};

void draw_text(cv::Mat& image, const std::string& text, cv::Point at, double scale = 0.45,
               const cv::Scalar& colour = cv::Scalar(0, 0, 0));
// Each value printed with `format` (printf) left of the area, level with its height.
void draw_y_labels(cv::Mat& image, const PlotAxes& axes, const std::vector<double>& values, const char* format);
// A filled swatch of `colour` with its label to the right; `at` is the swatch's lower left corner.
void draw_legend_entry(cv::Mat& image, cv::Point at, const cv::Scalar& colour, const std::string& label);

}  // namespace saccade
