// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace CLI {
class App;
}

namespace saccade::cli {

// Registers `saccade saliency INPUT... --out DIR` on the program's App. Its callback writes the
// maps of each image or video frame under DIR/<stem>/ and prints one JSON line per image or frame;
// it throws saccade::Error, naming the input, at the first input that fails.
void add_saliency_command(CLI::App& app);

}  // namespace saccade::cli
