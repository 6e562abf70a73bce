// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/cascade_detector.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

CascadeDetector::CascadeDetector(const CascadeDetectorConfig& config) : config_(config) {
    if (!(config.scale_factor > 1)) throw Error("cascade scale_factor must be > 1");
    if (!std::filesystem::is_regular_file(config.cascade))
        throw Error("cascade file " + config.cascade.string() + " does not exist or is not a regular file");
    // OpenCV reads the whole file before it parses it; its largest cascade has 2.6 MB.
    constexpr std::uintmax_t max_bytes = 64 << 20;
    if (const std::uintmax_t bytes = std::filesystem::file_size(config.cascade); bytes > max_bytes)
        throw Error("cascade file " + config.cascade.string() + " has " + std::to_string(bytes) +
                    " bytes; at most 64 MiB are read");
    bool loaded = false;
    try {
        loaded = classifier_.load(config.cascade.string()) && !classifier_.empty();
    } catch (const cv::Exception&) {  // a file that is XML but no cascade makes OpenCV throw
    }
    if (!loaded) throw Error("cascade file " + config.cascade.string() + " is not an OpenCV Haar or LBP cascade");
}

// cv::CascadeClassifier::detectMultiScale searches scale f = scale_factor^k on the image resized
// (INTER_LINEAR_EXACT) to round(size / f), at every 2nd pixel where f < 2 and every pixel where f >= 2,
// and groups the hits. Here each scale's resized image is cropped to the region (at an even
// origin, so that the crop keeps the grid) and searched at that one scale, f = 1; where the whole
// image's grid has every pixel, the crop is searched doubled at f = 2, which OpenCV halves back to
// the crop's own pixels and searches pixel by pixel. (A scale factor of 2 in those calls: with
// min = max window, a smaller one could add scales whose windows round to the same size.)
// Windows are clipped to the image, as detectMultiScale's are, and those that stick out of the
// region dropped. What can still differ: OpenCV skips the window after one that its first stage rejects,
// so the windows searched near the crop's left edge may not be the whole image's.
std::vector<cv::Rect> CascadeDetector::windows_in(cv::Rect region) {
    const cv::Size window = classifier_.getOriginalWindowSize();
    const auto size = [&](double f) { return cv::Size(cvRound(window.width * f), cvRound(window.height * f)); };
    std::vector<cv::Rect> windows, found;
    for (double factor = 1;; factor *= config_.scale_factor) {
        if (size(factor).width > region.width || size(factor).height > region.height) break;  // region ⊆ image
        if (size(factor).width < config_.min_size || size(factor).height < config_.min_size) continue;
        const float f = static_cast<float>(factor);  // OpenCV keeps the scales as float
        cv::resize(grey_, scaled_, {cvRound(grey_.cols / f), cvRound(grey_.rows / f)}, 0, 0, cv::INTER_LINEAR_EXACT);
        const int step = f >= 2 ? 1 : 2;
        const int x0 = static_cast<int>(region.x / f) / step * step, y0 = static_cast<int>(region.y / f) / step * step;
        const int x1 = std::min(scaled_.cols, static_cast<int>(std::ceil(static_cast<float>(region.br().x) / f)));
        const int y1 = std::min(scaled_.rows, static_cast<int>(std::ceil(static_cast<float>(region.br().y) / f)));
        if (x1 - x0 < window.width || y1 - y0 < window.height) continue;
        const cv::Mat crop = scaled_(cv::Range(y0, y1), cv::Range(x0, x1));
        if (step == 2) {
            classifier_.detectMultiScale(crop, found, 2.0, 0, 0, window, window);
        } else {
            cv::resize(crop, doubled_, {}, 2, 2, cv::INTER_NEAREST);
            classifier_.detectMultiScale(doubled_, found, 2.0, 0, 0, window * 2, window * 2);
            for (cv::Rect& r : found) r.x /= 2, r.y /= 2;
        }
        for (const cv::Rect& r : found) {
            const cv::Rect box = cv::Rect(cvRound((r.x + x0) * f), cvRound((r.y + y0) * f), size(f).width, size(f).height) &
                                 cv::Rect(0, 0, grey_.cols, grey_.rows);
            if ((box & region) == box) windows.push_back(box);
        }
    }
    return windows;
}

std::vector<Detection> CascadeDetector::detect(const cv::Mat& image, cv::Rect region) {
    region = clip_to_image(image, region);
    if (region.empty()) return {};
    const cv::Rect whole(0, 0, image.cols, image.rows);
    grey_crop(image, whole, grey_);
    std::vector<cv::Rect> boxes;
    std::vector<int> neighbours;
    if (region == whole) {
        classifier_.detectMultiScale(grey_, boxes, neighbours, config_.scale_factor, config_.min_neighbors, 0,
                                     {config_.min_size, config_.min_size});
    } else {
        boxes = windows_in(region);
        cv::groupRectangles(boxes, neighbours, config_.min_neighbors, 0.2);  // detectMultiScale's grouping
    }
    std::vector<Detection> detections;
    for (std::size_t i = 0; i < boxes.size(); ++i)
        detections.push_back({config_.identity, boxes[i], static_cast<double>(neighbours[i]), std::nullopt});
    sort_surest_first(detections);
    return detections;
}

}  // namespace saccade
