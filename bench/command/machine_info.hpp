// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a benchmark's figures depend on: the CPU, its cores, the Vulkan device.
#include <string>

namespace saccade::cli {

struct MachineInfo {
    std::string cpu;            // /proc/cpuinfo's model name
    unsigned cores = 0;         // hardware threads
    std::string vulkan_device;  // the device the vulkan backend takes by default; "none" without one
    std::string vulkan_driver;
};

MachineInfo describe_machine();

}  // namespace saccade::cli
