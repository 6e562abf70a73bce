// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade selftest`: every pass of both models on synthetic frames of a few sizes,
// odd ones among them, on the CPU and on a Vulkan device, compared pass by pass with the
// conformance tests' tolerances (src/conformance.hpp). One line per pass and case; exit status
// 0 when every pass is within its tolerance, 1 when one is not, 2 when no device is usable.
void add_selftest_command(CLI::App& app);

}  // namespace saccade::cli
