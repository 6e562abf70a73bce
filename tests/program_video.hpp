// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Videos, frame files and positions for the tests that run the `saccade` program on images and videos.
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>

#include "test_data.hpp"

namespace saccade::test {

// The first `count` frames of vtest.avi as an MJPG AVI: a short video keeps the tests fast.
inline cv::Size write_test_video(const std::filesystem::path& file, int count) {
    cv::VideoCapture source(saccade::test::data_file("vtest.avi").string());
    cv::VideoWriter writer;
    cv::Mat frame;
    for (int i = 0; i < count && source.read(frame); ++i) {
        if (!writer.isOpened())
            writer.open(file.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, frame.size());
        writer.write(frame);
    }
    return frame.size();
}

inline std::filesystem::path frame_file(const std::filesystem::path& folder, int frame, const std::string& map_name) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06d_%s.tiff", frame, map_name.c_str());
    return folder / name;
}

// A position of the program's JSON lines, {"x", "y"} in input pixels, inside the input.
inline void expect_inside(const nlohmann::json& point, cv::Size input_size) {
    EXPECT_GE(point["x"], 0.0);
    EXPECT_LT(point["x"], input_size.width);
    EXPECT_GE(point["y"], 0.0);
    EXPECT_LT(point["y"], input_size.height);
}

}  // namespace saccade::test
