// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade eval PRED_DIR --fixations FIX_DIR`: scores the maps of PRED_DIR against the
// human fixations of FIX_DIR by stem with AUC-Judd, shuffled AUC, NSS, CC, KL and SIM
// (docs/evaluation.md), prints the table and writes the JSON.
void add_eval_command(CLI::App& app);

}  // namespace saccade::cli
