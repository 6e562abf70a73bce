// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <string>

#include "engine.hpp"

namespace saccade {

std::string no_device_notice(const Error& error) {
    return std::string("no usable Vulkan device, using the CPU backend (") + error.what() + ")";
}

std::string device_lost_notice(const DeviceLost& lost) {
    return std::string("the Vulkan device was lost, continuing on the CPU backend (") + lost.what() + ")";
}

void throw_out_of_memory(const cv::Mat& frame) {
    throw Error("frame " + std::to_string(frame.cols) + "×" + std::to_string(frame.rows) + ": out of memory allocating its maps");
}

}  // namespace saccade
