// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "detection/cascade_detector.hpp"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

CascadeDetector::CascadeDetector(const CascadeDetectorConfig& config) : config_(config) {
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

std::vector<Detection> CascadeDetector::detect(const cv::Mat& image, cv::Rect region) {
    region = clip_to_image(image, region);
    if (region.empty()) return {};
    grey_crop(image, region, grey_);
    const int side = std::min(region.width, region.height);
    // A power of the scale factor, so that the scales searched in the region are those of the
    // whole image (and some smaller ones): an arbitrary factor would put them between the whole
    // image's, and a target found there could be missed in the FOA around it.
    const double upscale = side < config_.upscale_below
                               ? std::pow(config_.scale_factor, std::ceil(std::log(static_cast<double>(config_.upscale_below) / side) /
                                                                          std::log(config_.scale_factor)))
                               : 1.0;
    const cv::Mat* searched = &grey_;
    if (upscale > 1.0) {
        cv::resize(grey_, scaled_, {}, upscale, upscale, cv::INTER_LINEAR);
        searched = &scaled_;
    }
    std::vector<cv::Rect> boxes;
    std::vector<int> neighbours;
    classifier_.detectMultiScale(*searched, boxes, neighbours, config_.scale_factor, config_.min_neighbors, 0,
                                 {config_.min_size, config_.min_size});
    std::vector<Detection> detections;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const cv::Rect& b = boxes[i];
        const cv::Rect box(region.x + cvRound(b.x / upscale), region.y + cvRound(b.y / upscale),
                           cvRound(b.width / upscale), cvRound(b.height / upscale));
        detections.push_back({config_.identity, box, static_cast<double>(neighbours[i]), std::nullopt});
    }
    return detections;
}

}  // namespace saccade
