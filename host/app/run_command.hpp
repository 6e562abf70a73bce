// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade run --input VIDEO|IMAGE_DIR --task TASK.yaml --out DIR`: the attention
// controller over a video, with timeline.jsonl, summary.json, timeline.png, the annotated video
// and contact_sheet.png in DIR.
void add_run_command(CLI::App& app);

}  // namespace saccade::cli
