#pragma once
// The frames every row of `saccade bench` is timed on, read once so that each task sees the
// same images and no task's time includes decoding.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace saccade::cli {

struct BenchFrames {
    std::vector<cv::Mat> frames;     // BGR8, scaled to the bench size
    std::vector<double> decode_ms;   // VideoCapture::read of each frame, before scaling
};

// `count` frames from the start of the video; a shorter video is read again from its start.
// Throws saccade::Error for a file that is not a readable video.
BenchFrames read_bench_frames(const std::filesystem::path& video, cv::Size size, int count);

}  // namespace saccade::cli
