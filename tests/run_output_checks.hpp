// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a run of the controller that stopped after some frames (on an error or at its end) leaves
// in its output folder, checked the same way for every fault: complete and readable.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "program_fixture.hpp"

namespace saccade::test {

// The frames the annotated video holds when read back; −1 when it cannot be opened.
inline int annotated_video_frames(const fs::path& out) {
    cv::VideoCapture video((out / (fs::exists(out / "annotated.mp4") ? "annotated.mp4" : "annotated.avi")).string());
    if (!video.isOpened()) return -1;
    int frames = 0;
    for (cv::Mat frame; video.read(frame);) ++frames;
    return frames;
}

// timeline.jsonl has one line for each of the `frames` frames, numbered from 0, summary.json
// counts them, the annotated video is finalised with them, and both pictures decode.
inline void expect_complete_outputs(const fs::path& out, long frames) {
    const std::vector<json> lines = json_lines(read_text(out / "timeline.jsonl"));
    ASSERT_EQ(static_cast<long>(lines.size()), frames);
    for (long i = 0; i < frames; ++i) EXPECT_EQ(lines[i]["frame"], i);
    EXPECT_EQ(json::parse(read_text(out / "summary.json"))["frames"], frames);
    EXPECT_EQ(annotated_video_frames(out), frames) << "the annotated video is finalised with every frame";
    EXPECT_FALSE(cv::imread((out / "timeline.png").string()).empty());
    EXPECT_FALSE(cv::imread((out / "contact_sheet.png").string()).empty());
}

}  // namespace saccade::test
