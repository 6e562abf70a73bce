// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The frames every row of `saccade bench` is timed on, read once so that each task sees the
// same images and no task's time includes decoding.
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace saccade::cli {

// A video read frame by frame, from its start again when it ends, each frame scaled to `size`.
class LoopingVideo {
public:
    // Throws saccade::Error for a file that is not a readable video.
    LoopingVideo(const std::filesystem::path& video, cv::Size size);
    // The next frame into `scaled`; returns the milliseconds VideoCapture::read took, before scaling.
    double read(cv::Mat& scaled);

private:
    std::filesystem::path path_;
    cv::Size size_;
    cv::VideoCapture capture_;
    cv::Mat frame_;
    bool any_read_ = false;
};

struct BenchFrames {
    std::vector<cv::Mat> frames;     // BGR8, scaled to the bench size
    std::vector<double> decode_ms;   // VideoCapture::read of each frame, before scaling
};

// `count` frames from the start of the video. Throws saccade::Error as LoopingVideo does.
BenchFrames read_bench_frames(const std::filesystem::path& video, cv::Size size, int count);

}  // namespace saccade::cli
