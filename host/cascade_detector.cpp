#include "cascade_detector.hpp"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

CascadeDetector::CascadeDetector(const std::filesystem::path& cascade, const CascadeOptions& options)
    : options_(options) {
    if (!classifier_.load(cascade.string())) throw Error(cascade.string() + ": not an OpenCV cascade file");
}

std::optional<Detection> CascadeDetector::detect(const cv::Mat& image, cv::Rect region) {
    if (image.empty() || image.type() != CV_8UC3) throw Error("cascade detector: a BGR8 image is expected");
    region &= cv::Rect(0, 0, image.cols, image.rows);
    if (region.width < options_.min_size.width || region.height < options_.min_size.height) return std::nullopt;
    cv::cvtColor(image(region), gray_, cv::COLOR_BGR2GRAY);
    // The cascades of opencv-data were trained on equalised faces.
    cv::equalizeHist(gray_, gray_);
    std::vector<cv::Rect> hits;
    classifier_.detectMultiScale(gray_, hits, options_.scale_factor, options_.min_neighbors, 0, options_.min_size);
    if (hits.empty()) return std::nullopt;
    const cv::Rect largest = *std::ranges::max_element(hits, {}, &cv::Rect::area);
    return Detection{largest + region.tl(), std::nullopt};
}

}  // namespace saccade
