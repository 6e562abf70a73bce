// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "frame_input.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <string>

#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"
#include "saccade/pipeline.hpp"

namespace saccade {

namespace {

std::string describe(const cv::Mat& frame) {
    return std::to_string(frame.cols) + "×" + std::to_string(frame.rows) + " " + cv::typeToString(frame.type());
}

void check_size(const cv::Mat& frame, const Config& config) {
    if (frame.empty()) throw Error("frame is empty");
    if (config.model == Model::itti) {
        config.for_frame(frame.cols, frame.rows);  // names the keys to change for a frame too small
        return;
    }
    const int side = config.min_frame_side();
    if (frame.cols < side || frame.rows < side)
        throw Error("frame " + std::to_string(frame.cols) + "×" + std::to_string(frame.rows) + " is smaller than the " +
                    std::to_string(side) + "×" + std::to_string(side) + " cells of a fovea level (goncalves.size)");
}

// Refused before anything is allocated: with the kernel's overcommit a too large allocation
// succeeds, and the OOM killer ends the process when the passes touch it.
void check_memory(const cv::Mat& frame) {
    if (frame.total() <= max_frame_pixels()) return;
    const auto mib = [](double bytes) { return std::to_string(std::llround(bytes / (1 << 20))); };
    throw Error("frame " + describe(frame) + " needs about " + mib(working_bytes_per_pixel * static_cast<double>(frame.total())) +
                " MiB for its maps; this machine has " + mib(static_cast<double>(physical_memory_bytes())) + " MiB");
}

}  // namespace

// Asked of the system once: every frame is checked against it.
std::uint64_t physical_memory_bytes() {
    static const std::uint64_t bytes =
        static_cast<std::uint64_t>(sysconf(_SC_PHYS_PAGES)) * static_cast<std::uint64_t>(sysconf(_SC_PAGE_SIZE));
    return bytes;
}

std::uint64_t max_frame_pixels() {
    return static_cast<std::uint64_t>(static_cast<double>(physical_memory_bytes()) / working_bytes_per_pixel);
}

const cv::Mat& as_bgr8(const cv::Mat& frame, const Config& config, cv::Mat& converted) {
    check_size(frame, config);
    check_memory(frame);
    const int depth = frame.depth(), channels = frame.channels();
    if (depth != CV_8U && depth != CV_16U)
        throw Error("frame " + describe(frame) + " has an unsupported depth: 8- or 16-bit unsigned expected");
    if (channels != 1 && channels != 3 && channels != 4)
        throw Error("frame " + describe(frame) + " has " + std::to_string(channels) +
                    " channels: grey, BGR or BGRA expected");
    if (depth == CV_8U && channels == 3) return frame;
    const cv::Mat* source = &frame;
    cv::Mat eight_bit;
    if (depth == CV_16U) {
        frame.convertTo(eight_bit, CV_8U, 255.0 / 65535.0);
        source = &eight_bit;
    }
    if (channels == 1)
        cv::cvtColor(*source, converted, cv::COLOR_GRAY2BGR);
    else if (channels == 4)
        cv::cvtColor(*source, converted, cv::COLOR_BGRA2BGR);
    else
        source->copyTo(converted);
    return converted;
}

}  // namespace saccade
