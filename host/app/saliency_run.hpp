// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `saccade saliency` does, without its command line: its options, and the run that writes
// the maps of one input after another through one pipeline. The program's command runs it over
// every input in one process; the Python package's batch (python3 -m saccade.batch) runs it in
// each worker of a Dask cluster, one input a task, with the same options parsed the same way.
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "app/cli_support.hpp"
#include "app/map_writer.hpp"

namespace saccade::cli {

struct SaliencyOptions {
    std::vector<std::string> inputs;
    std::vector<std::string> rights;  // model goncalves: the right image or video of each input
    std::string out;
    BackendOptions backend;
    std::string config_file;
    int fixations = 5;
    int every = 1;
    bool flat = false;
    std::string size;  // "input" or "map"; empty: input with --flat, else map
    std::string format = "tiff";
    Postprocess steps;
    std::string peer;  // "spectral_residual": OpenCV's map instead of saccade's
    bool quiet = false;

    MapOutputOptions outputs() const;
};

// Registers the command's inputs and options (not its callback) on `command`, into `options`.
void add_saliency_options(CLI::App& command, SaliencyOptions& options);

// --config FILE, or the defaults, checked against the other options: --size, --peer and --right
// (one a input, model goncalves only). `inputs` and `rights` count the expanded lists.
Config load_saliency_config(const SaliencyOptions& options, std::size_t inputs, std::size_t rights);

// The inputs as given, each folder replaced by the images in it, in name order; throws
// saccade::Error for a folder without an image.
std::vector<std::string> expand_folders(const std::vector<std::string>& inputs);

// One pipeline, the configuration's model's, that writes the maps of one input after another.
class SaliencyRun {
public:
    // Each image or frame's JSON line goes to `emit`, in order.
    using Emit = std::function<void(const std::string& line)>;
    SaliencyRun(const SaliencyOptions& options, const Config& config, Emit emit);
    ~SaliencyRun();
    SaliencyRun(const SaliencyRun&) = delete;
    SaliencyRun& operator=(const SaliencyRun&) = delete;

    // Writes the maps of one input (and its right image or video, or "") through `writer`;
    // quiet: no progress line of a video's frames. Throws saccade::Error naming the input; a lost
    // device stays a DeviceLost.
    void process(MapWriter& writer, const std::string& input, const std::string& right, bool quiet);

private:
    class Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace saccade::cli
