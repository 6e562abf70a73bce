// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "fuzz_inputs.hpp"

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "saccade/pipeline.hpp"
#include "saccade/attention/task_file.hpp"

namespace saccade::fuzz {

namespace {

std::string text(Bytes bytes) { return {reinterpret_cast<const char*>(bytes.data()), bytes.size()}; }

// A shallow pyramid (levels 0…3), so that frames from 8×8 on are valid and each input runs in
// well under a millisecond.
Config small_pyramid() {
    Config config;
    config.feature_maps.centers = {1};
    config.feature_maps.deltas = {1, 2};
    config.feature_maps.map_level = 1;
    return config;
}

}  // namespace

void config_input(Bytes bytes) { parse_config(text(bytes), "fuzz.yaml"); }

void task_input(Bytes bytes) { parse_task(text(bytes), "fuzz.yaml", "fuzz-folder-that-does-not-exist"); }

void frame_input(Bytes bytes) {
    constexpr std::size_t header = 5;
    if (bytes.size() < header) return;
    const int rows = 1 + bytes[0] % 64 * 4, cols = 1 + bytes[1] % 64 * 4;  // 1 … 253
    const int depth = bytes[2] % 8, channels = 1 + bytes[3] % 5;          // every depth, 1 … 5 channels
    const int type = CV_MAKETYPE(depth, channels);
    const std::size_t padding = bytes[4] % 16 * CV_ELEM_SIZE1(type);
    const std::size_t row_bytes = static_cast<std::size_t>(cols) * CV_ELEM_SIZE(type) + padding;
    std::vector<std::uint8_t> pixels(row_bytes * rows);
    const Bytes content = bytes.subspan(header);
    for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = content.empty() ? 0 : content[i % content.size()];
    const cv::Mat frame(rows, cols, type, pixels.data(), row_bytes);
    static Pipeline pipeline(small_pyramid());  // kept across inputs: sizes change as in a real stream
    pipeline.reset();
    pipeline.process(frame);
    cv::Mat next;
    cv::bitwise_not(frame, next);  // a different second frame, for surprise
    pipeline.process(next);
}

}  // namespace saccade::fuzz
