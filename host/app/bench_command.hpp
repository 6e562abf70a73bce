// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade bench`: the paper's Table I on this machine (capture, maps per backend,
// per-pass device times, searches in the FOA and the whole image, a controller step) beside
// OpenCV's saliency module, on the same real frames; a table on stdout, JSON with --json.
void add_bench_command(CLI::App& app);

}  // namespace saccade::cli
