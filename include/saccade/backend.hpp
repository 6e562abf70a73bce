// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What both pipelines (saccade::Pipeline, saccade::FoveaPipeline) run on.
#include <cstdint>
#include <string>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

enum class Backend { cpu, vulkan, automatic };
std::string to_string(Backend backend);
Backend parse_backend(const std::string& name);  // "cpu", "vulkan", "auto"

struct PipelineOptions {
    bool keep_features = false;  // also return the 54 feature maps
    // The Vulkan device (an index of list_vulkan_devices()); −1: the environment variable
    // SACCADE_VK_DEVICE, else a discrete GPU, then an integrated one, then a CPU device.
    int device = -1;
};

// The most pixels a frame may have here: its maps must fit in the machine's physical memory.
// Pipeline::process refuses larger frames with saccade::Error; a reader can refuse them before
// it decodes them.
std::uint64_t max_frame_pixels();

}  // namespace saccade
