// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// A camera that stops delivering (unplugged, its driver gone, a read that timed out): the run
// ends with an error that names the camera and the frames it gave, every output of those frames
// is complete and readable, and a run built afterwards (a new controller and pipeline) goes on.
// The camera is the test's own capture, given to the run through FrameSource's seam: the frames
// of Megamind.avi, then none.
#include <memory>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "app/frame_source.hpp"
#include "program_fixture.hpp"
#include "run_output_checks.hpp"
#include "app/run_session.hpp"
#include "saccade/error.hpp"
#include "test_data.hpp"

namespace {

using namespace saccade;
using namespace saccade::test;

const fs::path face_task = fs::path(SACCADE_SOURCE_DIR) / "examples" / "tasks" / "megamind_face.yaml";

// The two ways an OpenCV camera says that it stopped: read() fails (V4L2 for a device that went
// away or gave no frame within its select timeout), or read() succeeds with an empty image.
enum class Stop { read_fails, empty_image };

class StoppingCamera : public cv::VideoCapture {
public:
    StoppingCamera(std::vector<cv::Mat> frames, Stop stop) : frames_(std::move(frames)), stop_(stop) {}
    bool isOpened() const override { return true; }
    bool read(cv::OutputArray image) override {
        if (next_ < frames_.size()) {
            frames_[next_++].copyTo(image);
            return true;
        }
        image.release();
        return stop_ == Stop::empty_image;
    }

private:
    std::vector<cv::Mat> frames_;
    Stop stop_;
    std::size_t next_ = 0;
};

std::unique_ptr<cv::VideoCapture> camera_stopping_after(int frames, Stop stop) {
    cv::VideoCapture video(data_file("Megamind.avi").string());
    std::vector<cv::Mat> delivered(frames);
    for (cv::Mat& frame : delivered) EXPECT_TRUE(video.read(frame));
    return std::make_unique<StoppingCamera>(std::move(delivered), stop);
}

class CameraFaults : public ProgramFixture, public ::testing::WithParamInterface<Stop> {};

TEST_P(CameraFaults, ACameraThatStopsEndsTheRunWithCompleteOutputsAndANewRunGoesOn) {
    cli::RunOptions options{.input = "camera:0", .task = face_task.string(), .out = out().string(), .quiet = true};
    try {
        cli::run_controller(options, cli::FrameSource("camera:0", camera_stopping_after(12, GetParam())));
        FAIL() << "the run ended without an error when the camera stopped";
    } catch (const Error& error) {
        EXPECT_STREQ(error.what(), "camera:0: the camera stopped delivering after 12 frames");
    }
    expect_complete_outputs(out(), 12);

    options.out = temp("again").string();
    options.max_frames = 5;
    cli::run_controller(options, cli::FrameSource("camera:0", camera_stopping_after(8, GetParam())));
    expect_complete_outputs(temp("again"), 5);
}

INSTANTIATE_TEST_SUITE_P(Stops, CameraFaults, ::testing::Values(Stop::read_fails, Stop::empty_image),
                         [](const auto& info) { return info.param == Stop::read_fails ? "ReadFails" : "EmptyImage"; });

TEST(CameraSource, ACaptureThatIsNotOpenIsRefused) {
    EXPECT_THROW(cli::FrameSource("camera:3", std::make_unique<cv::VideoCapture>()), Error);
    EXPECT_THROW(cli::FrameSource("camera:3", nullptr), Error);
}

}  // namespace
