// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/detector.hpp"

#include <algorithm>
#include <tuple>

#include <opencv2/imgproc.hpp>

namespace saccade {

void sort_surest_first(std::vector<Detection>& detections) {
    const auto key = [](const Detection& d) { return std::make_tuple(-d.score, d.box.y, d.box.x, d.box.height, d.box.width); };
    std::sort(detections.begin(), detections.end(), [&](const Detection& a, const Detection& b) { return key(a) < key(b); });
}

cv::Rect clip_to_image(const cv::Mat& image, cv::Rect region) { return region & cv::Rect(0, 0, image.cols, image.rows); }

void grey_crop(const cv::Mat& image, cv::Rect region, cv::Mat& grey) {
    const cv::Mat crop = image(region);
    if (crop.channels() == 1)
        crop.copyTo(grey);
    else
        cv::cvtColor(crop, grey, crop.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
}

}  // namespace saccade
