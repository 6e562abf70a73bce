// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// One Vulkan physical device as `saccade devices` lists it; `index` is what `--device` and
// SACCADE_VK_DEVICE take.
struct DeviceInfo {
    int index = 0;
    std::string name;
    std::string type;    // discrete, integrated, virtual, cpu or other
    std::string driver;  // driver name and version information, where the device reports it
    std::string api_version;
    bool has_compute_queue = false;
    std::uint32_t max_workgroup_invocations = 0;
    std::uint64_t max_storage_buffer_range = 0;
    std::uint32_t max_push_constants_size = 0;
    float timestamp_period_ns = 0;  // 0: no timestamps on compute queues
    bool chosen_by_default = false;  // the device the vulkan backend takes without --device
};

// Throws saccade::Error when there is no Vulkan loader or no instance can be created.
std::vector<DeviceInfo> list_vulkan_devices();
// The device the vulkan backend takes for `requested` (as PipelineOptions::device: −1 for
// SACCADE_VK_DEVICE, else the default). Throws saccade::Error for no loader, no device, an index
// out of range or a device without a compute queue (a pipeline also refuses one below Vulkan 1.1).
DeviceInfo vulkan_device(int requested = -1);

}  // namespace saccade
