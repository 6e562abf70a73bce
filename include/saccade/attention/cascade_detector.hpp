// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <filesystem>

#include <opencv2/objdetect.hpp>

#include "saccade/attention/detector.hpp"

namespace saccade {

struct CascadeDetectorConfig {
    std::filesystem::path cascade;  // OpenCV Haar or LBP cascade XML
    int identity = 0;               // the target these detections stand for
    double scale_factor = 1.1;      // cv::CascadeClassifier::detectMultiScale
    int min_neighbors = 3;
    int min_size = 24;              // pixels: the smallest window searched
};

// The paper's detector: an OpenCV cascade, run on the region only. A region smaller than the
// image is searched with the windows of the whole image's search that lie inside it (the same
// scales, pixel grid and resampled pixels; see windows_in for what can differ), so that an FOA
// around a target the whole image shows finds it as the whole-image search does. It costs the
// whole frame's grey conversion and resizing at every scale, and the windows inside the region.
class CascadeDetector final : public Detector {
public:
    explicit CascadeDetector(const CascadeDetectorConfig& config);  // throws Error for a missing or bad file
    using Detector::detect;
    std::vector<Detection> detect(const cv::Mat& image, cv::Rect region) override;

private:
    // The raw (ungrouped) windows of the whole image's search that lie inside `region`.
    std::vector<cv::Rect> windows_in(cv::Rect region);

    CascadeDetectorConfig config_;
    cv::CascadeClassifier classifier_;
    cv::Mat grey_, scaled_, doubled_;
};

}  // namespace saccade
