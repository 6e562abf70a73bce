// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/heatmap.hpp"

#include <algorithm>
#include <string>

#include <opencv2/imgproc.hpp>

namespace saccade::cli {

cv::Mat to_bgr8(const cv::Mat& image) {
    cv::Mat image8;
    image.convertTo(image8, CV_8U, image.depth() == CV_16U ? 255.0 / 65535.0 : 1.0);
    cv::Mat bgr;
    switch (image8.channels()) {
    case 1: cv::cvtColor(image8, bgr, cv::COLOR_GRAY2BGR); break;
    case 4: cv::cvtColor(image8, bgr, cv::COLOR_BGRA2BGR); break;
    default: bgr = image8;
    }
    return bgr;
}

namespace {

cv::Mat colour_map(const cv::Mat& saliency, cv::Size size) {
    double peak = 0;
    cv::minMaxLoc(saliency, nullptr, &peak);
    cv::Mat upsampled;
    cv::resize(saliency, upsampled, size, 0, 0, cv::INTER_LINEAR);
    cv::Mat grey;
    upsampled.convertTo(grey, CV_8U, peak > 0 ? 255.0 / peak : 0.0);
    cv::Mat coloured;
    cv::applyColorMap(grey, coloured, cv::COLORMAP_JET);
    return coloured;
}

// White on a black outline, so that the marks stay visible on any colour of the map.
void draw_fixations(cv::Mat& canvas, const std::vector<Fixation>& fixations) {
    const int radius = std::max(6, std::min(canvas.cols, canvas.rows) / 24);
    const double font_scale = radius / 20.0;
    for (std::size_t i = 0; i < fixations.size(); ++i) {
        const cv::Point centre = fixations[i].position;
        const std::string number = std::to_string(i + 1);
        int baseline = 0;
        const cv::Size text = cv::getTextSize(number, cv::FONT_HERSHEY_SIMPLEX, font_scale, 2, &baseline);
        const cv::Point text_origin = centre + cv::Point(-text.width / 2, text.height / 2);
        for (const auto& [colour, thickness] : {std::pair{cv::Scalar::all(0), 4}, std::pair{cv::Scalar::all(255), 2}}) {
            cv::circle(canvas, centre, radius, colour, thickness, cv::LINE_AA);
            cv::putText(canvas, number, text_origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, colour, thickness,
                        cv::LINE_AA);
        }
    }
}

}  // namespace

cv::Mat render_heatmap(const cv::Mat& image, const cv::Mat& saliency, const std::vector<Fixation>& fixations) {
    cv::Mat canvas;
    cv::addWeighted(to_bgr8(image), 0.5, colour_map(saliency, image.size()), 0.5, 0.0, canvas);
    draw_fixations(canvas, fixations);
    return canvas;
}

}  // namespace saccade::cli
