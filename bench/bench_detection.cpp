// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Detection in the FOA against the whole image (DESIGN.md, Conventions): a Haar face cascade on
// 60 frames of Megamind.avi (720×528) after its fade-in from black. The FOA is the top-down window around the face as
// the host keeps it: the last box found in it, grown by the margin. Each benchmark reports the
// time per frame and the share of frames in which the face was found, so that a speed-up is
// never quoted without what it finds.
#include <filesystem>
#include <optional>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core/utility.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/attention/cascade_detector.hpp"
#include "saccade/attention/foa.hpp"
#include "saccade/attention/host_config.hpp"
#include "sample_data.hpp"

namespace {

const std::filesystem::path face_cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";
// Haar windows from 80 pixels: the face in these frames is about 160 wide, and the smaller
// windows only find false alarms.
const saccade::CascadeDetectorConfig options{.cascade = face_cascade, .min_size = 80};

// The surest face in the region, if any.
std::optional<saccade::Detection> face_in(saccade::CascadeDetector& detector, const cv::Mat& frame, cv::Rect region) {
    std::optional<saccade::Detection> best;
    for (const saccade::Detection& d : detector.detect(frame, region))
        if (!best || d.score > best->score) best = d;
    return best;
}

std::vector<cv::Mat> sample_frames(int count) {
    const auto path = sample_file("Megamind.avi");
    cv::VideoCapture video(path.string());
    if (!video.isOpened()) throw std::runtime_error("cannot open " + path.string() + ": run scripts/setup");
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    for (int i = 0; i < 4; ++i) video.read(frame);  // black: the fade-in
    while (static_cast<int>(frames.size()) < count && video.read(frame)) frames.push_back(frame.clone());
    return frames;
}

const std::vector<cv::Mat>& frames() {
    static const std::vector<cv::Mat> sample = sample_frames(60);
    return sample;
}

void report(benchmark::State& state, long found, long searched) {
    state.counters["found_share"] = double(found) / double(searched);
    state.counters["frames_per_s"] = benchmark::Counter(double(searched), benchmark::Counter::kIsRate);
}

void BM_FaceWholeImage(benchmark::State& state) {
    cv::setNumThreads(1);
    saccade::CascadeDetector detector(options);
    long found = 0, searched = 0;
    for (auto _ : state)
        for (const cv::Mat& frame : frames()) {
            found += !detector.detect(frame).empty();
            ++searched;
        }
    report(state, found, searched);
}

void BM_FaceInTopDownFoa(benchmark::State& state) {
    cv::setNumThreads(1);
    saccade::CascadeDetector detector(options);
    const saccade::FoaConfig foa;  // margin ¼ of the face on each side
    const cv::Mat& first = frames().front();
    const auto start = face_in(detector, first, {0, 0, first.cols, first.rows});
    if (!start) {
        state.SkipWithError("no face in the first frame to start from");
        return;
    }
    long found = 0, searched = 0;
    for (auto _ : state) {
        cv::Rect last = start->box;
        for (const cv::Mat& frame : frames()) {
            const auto face = face_in(detector, frame, saccade::top_down_foa(last, frame.size(), foa));
            if (face) last = face->box;  // lost: keep looking at the last region (tt)
            found += face.has_value();
            ++searched;
        }
    }
    report(state, found, searched);
}

}  // namespace

BENCHMARK(BM_FaceWholeImage)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_FaceInTopDownFoa)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_MAIN();
