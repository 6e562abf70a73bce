#pragma once
// The frames `saccade run` works on: a video file, a folder of images (in name order) or a camera
// (`camera:N`, OpenCV's device N).
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace saccade::cli {

class FrameSource {
public:
    // Throws saccade::Error for a missing input, an empty folder, a file or camera OpenCV cannot open.
    explicit FrameSource(const std::string& input);
    // The next frame; false at the end. Throws for an image in the folder that cannot be read.
    bool read(cv::Mat& frame);
    long declared_frames() const { return declared_; }  // <= 0: unknown
    long frames_read() const { return read_; }
    // Throws saccade::Error when a video ended before the frame count its container declares, or
    // a camera stopped delivering.
    void check_complete() const;

private:
    std::filesystem::path input_;
    std::vector<std::filesystem::path> images_;
    cv::VideoCapture video_;
    long declared_ = 0, read_ = 0;
    bool camera_ = false;
};

}  // namespace saccade::cli
