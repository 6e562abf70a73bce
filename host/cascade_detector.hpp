#pragma once
#include <filesystem>

#include <opencv2/objdetect.hpp>

#include "detector.hpp"

namespace saccade {

struct CascadeOptions {
    double scale_factor = 1.1;  // window growth between scales (OpenCV's default)
    int min_neighbors = 3;      // overlapping hits that make a detection (OpenCV's default)
    cv::Size min_size{24, 24};  // smallest window, pixels: the classic Haar training size
};

// A Haar or LBP cascade of OpenCV, the paper's detector. Of several hits in the region it takes
// the largest: the target, where others are parts or false alarms.
class CascadeDetector : public Detector {
public:
    // Throws saccade::Error naming the file when it is no cascade.
    explicit CascadeDetector(const std::filesystem::path& cascade, const CascadeOptions& options = {});
    std::optional<Detection> detect(const cv::Mat& image, cv::Rect region) override;

private:
    cv::CascadeClassifier classifier_;
    CascadeOptions options_;
    cv::Mat gray_;
};

}  // namespace saccade
