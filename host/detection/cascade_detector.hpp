// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <filesystem>

#include <opencv2/objdetect.hpp>

#include "detection/detector.hpp"

namespace saccade {

struct CascadeDetectorConfig {
    std::filesystem::path cascade;  // OpenCV Haar or LBP cascade XML
    int identity = 0;               // the target these detections stand for
    double scale_factor = 1.1;      // cv::CascadeClassifier::detectMultiScale
    int min_neighbors = 3;
    int min_size = 24;              // pixels of the searched image, after upscaling
    // A region whose smaller side is under this many pixels is upscaled to at least it before the
    // search (by a power of scale_factor), so that a tight FOA around a small target still holds
    // the cascade's window.
    int upscale_below = 96;
};

// The paper's detector: an OpenCV cascade, run on the region only.
class CascadeDetector final : public Detector {
public:
    explicit CascadeDetector(const CascadeDetectorConfig& config);  // throws Error for a missing or bad file
    using Detector::detect;
    std::vector<Detection> detect(const cv::Mat& image, cv::Rect region) override;

private:
    CascadeDetectorConfig config_;
    cv::CascadeClassifier classifier_;
    cv::Mat grey_, scaled_;
};

}  // namespace saccade
