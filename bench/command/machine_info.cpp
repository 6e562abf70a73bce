// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/machine_info.hpp"

#include <fstream>
#include <thread>

#include "saccade/devices.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            return colon == std::string::npos ? line : line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown";
}

}  // namespace

MachineInfo describe_machine() {
    MachineInfo info{.cpu = cpu_model(), .cores = std::thread::hardware_concurrency(), .vulkan_device = "none"};
    try {
        for (const DeviceInfo& device : list_vulkan_devices())
            if (device.chosen_by_default) {
                info.vulkan_device = device.name;
                info.vulkan_driver = device.driver;
            }
    } catch (const Error&) {
        // No loader: the machine has no Vulkan device, which "none" says.
    }
    return info;
}

}  // namespace saccade::cli
