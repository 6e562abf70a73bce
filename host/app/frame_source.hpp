// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The frames `saccade run` works on: a video file, a folder of images (in name order) or a camera
// (`camera:N`, OpenCV's device N).
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace saccade::cli {

// N of `camera:N`, or none for any other input. Throws saccade::Error for `camera:` followed by
// anything but a device number (the message does not name the input: the caller does).
std::optional<int> camera_index(const std::string& input);

class FrameSource {
public:
    // Throws saccade::Error for a missing input, an empty folder, a file or camera OpenCV cannot open.
    explicit FrameSource(const std::string& input);
    // A camera opened by the caller: `name` is what errors call it. The seam through which a test
    // gives the run a capture that stops delivering, as an unplugged camera does.
    FrameSource(const std::string& name, std::unique_ptr<cv::VideoCapture> camera);
    // The next frame; false at the end (also for a capture that says it read an empty image, as
    // some camera drivers do when the device goes away). Throws for an image in the folder that
    // cannot be read.
    bool read(cv::Mat& frame);
    long declared_frames() const { return declared_; }  // <= 0: unknown
    long frames_read() const { return read_; }
    // Throws saccade::Error when a video ended before the frame count its container declares, or
    // a camera stopped delivering.
    void check_complete() const;

private:
    std::filesystem::path input_;
    std::vector<std::filesystem::path> images_;
    std::unique_ptr<cv::VideoCapture> video_;  // none for a folder
    long declared_ = 0, read_ = 0;
    bool camera_ = false;
};

}  // namespace saccade::cli
