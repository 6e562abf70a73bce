// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/devices_command.hpp"

#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "saccade/devices.hpp"

namespace saccade::cli {

namespace {

void print_devices() {
    const std::vector<DeviceInfo> devices = list_vulkan_devices();
    if (devices.empty()) std::cout << "no Vulkan device (no driver, ICD, is installed)\n";
    for (const DeviceInfo& d : devices) {
        std::cout << fmt::format("{}{} {} ({}, Vulkan {}), driver {}\n", d.index, d.chosen_by_default ? "*" : " ", d.name,
                                 d.type, d.api_version, d.driver);
        std::cout << fmt::format("   compute queue: {}, workgroup invocations <= {}, storage buffer <= {} bytes, "
                                 "push constants <= {} bytes, timestamps: {}\n",
                                 d.has_compute_queue ? "yes" : "no", d.max_workgroup_invocations,
                                 d.max_storage_buffer_range, d.max_push_constants_size,
                                 d.timestamp_period_ns > 0 ? fmt::format("{} ns a tick", d.timestamp_period_ns) : "no");
    }
}

}  // namespace

void add_devices_command(CLI::App& app) {
    CLI::App* command = app.add_subcommand("devices", "List the Vulkan devices the vulkan backend can run on");
    command->footer("* marks the default choice: a discrete GPU, then an integrated one, then a CPU device "
                    "(lavapipe). --device N or SACCADE_VK_DEVICE=N picks another.");
    command->callback(print_devices);
}

}  // namespace saccade::cli
