// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade devices`: one line per Vulkan device with its index (what --device and
// SACCADE_VK_DEVICE take), type, driver and the limits the passes depend on; the device the
// vulkan backend takes by default is marked. Throws saccade::Error without a Vulkan loader.
void add_devices_command(CLI::App& app);

}  // namespace saccade::cli
