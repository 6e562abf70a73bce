#pragma once
#include <optional>

#include <opencv2/core.hpp>

namespace saccade {

// One detection of the current target.
struct Detection {
    cv::Rect box;  // image pixels
    // The target's position in the camera frame (x right, y down, z forward, metres), where the
    // detector knows depth; else the tracker works in the image plane.
    std::optional<cv::Vec3d> position;
};

// Searches an image region for the current target (the main paper applies its classifiers in
// the FOA only, which is what makes detection cheap). The region is clipped to the image; the
// whole image is the comparison mode. Not thread-safe: detectors keep their buffers.
class Detector {
public:
    virtual ~Detector() = default;
    // The target inside `region` of `image` (BGR8), or none.
    virtual std::optional<Detection> detect(const cv::Mat& image, cv::Rect region) = 0;
};

}  // namespace saccade
