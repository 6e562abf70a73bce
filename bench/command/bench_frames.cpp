// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/bench_frames.hpp"

#include <opencv2/imgproc.hpp>

#include "bench/command/stopwatch.hpp"
#include "app/cli_support.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

LoopingVideo::LoopingVideo(const std::filesystem::path& video, cv::Size size)
    : path_(video), size_(size), capture_(open_video(video.string())) {
    if (!capture_.isOpened()) throw Error("bench: cannot open the video " + video.string());
}

double LoopingVideo::read(cv::Mat& scaled) {
    bool read = false;
    double ms = time_ms([&] { read = capture_.read(frame_); });
    if (!read) {
        if (!any_read_) throw Error("bench: no frame could be read from " + path_.string());
        capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
        ms = time_ms([&] { read = capture_.read(frame_); });
        if (!read) throw Error("bench: " + path_.string() + " cannot be read again from its start");
    }
    any_read_ = true;
    cv::resize(frame_, scaled, size_, 0, 0, cv::INTER_AREA);
    return ms;
}

BenchFrames read_bench_frames(const std::filesystem::path& video, cv::Size size, int count) {
    LoopingVideo source(video, size);
    BenchFrames result;
    for (int i = 0; i < count; ++i) {
        cv::Mat scaled;  // each frame its own buffer: the rows keep them all
        result.decode_ms.push_back(source.read(scaled));
        result.frames.push_back(std::move(scaled));
    }
    return result;
}

}  // namespace saccade::cli
