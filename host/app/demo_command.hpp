// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade demo [--experiment 1|2] [--out DIR] …`: the main paper's experiments in the
// simulated world, with the outputs of `saccade run`.
void add_demo_command(CLI::App& app);

}  // namespace saccade::cli
