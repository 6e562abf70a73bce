// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/saliency_command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "app/saliency_run.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

// Flushed line by line, so that a program reading the output sees each frame as it is done.
void print(const std::string& line) { std::cout << line << std::endl; }

// One input fails alone: its error goes to stderr as it is met and the others go on; the run
// fails at the end. A lost device ends the run (every input after it would fail the same way).
void run_saliency(const SaliencyOptions& options) {
    const std::vector<std::string> inputs = expand_folders(options.inputs), rights = expand_folders(options.rights);
    SaliencyRun run(options, load_saliency_config(options, inputs.size(), rights.size()), print);
    MapWriter writer(options.out, options.outputs());
    const auto right_of = [&](std::size_t i) { return rights.empty() ? std::string() : rights[i]; };
    if (inputs.size() == 1) return run.process(writer, inputs.front(), right_of(0), options.quiet);
    ProgressLine progress("saliency", static_cast<long>(inputs.size()), options.quiet, "input");
    std::vector<std::string> failed;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        try {
            run.process(writer, inputs[i], right_of(i), true);
        } catch (const DeviceLost&) {
            throw;
        } catch (const Error& error) {
            spdlog::error("{}", one_line(error.what()));
            failed.push_back(inputs[i]);
        }
        progress.show(static_cast<long>(i) + 1);
    }
    if (failed.empty()) return;
    std::string names = failed.front();
    for (std::size_t i = 1; i < std::min<std::size_t>(failed.size(), 5); ++i) names += ", " + failed[i];
    if (failed.size() > 5) names += ", …";
    throw Error(fmt::format("{} of {} inputs failed ({}); the others' maps are written", failed.size(), inputs.size(), names));
}

}  // namespace

void add_saliency_command(CLI::App& app) {
    auto options = std::make_shared<SaliencyOptions>();
    CLI::App* command = app.add_subcommand(
        "saliency", "Write the saliency and surprise maps of images and videos; one JSON line per image or frame");
    command->footer(
        "An image's files go to DIR/<stem>/: saliency.tiff, conspicuity_{intensity,color,orientation}.tiff "
        "(float32, at the map level) and heatmap.png (the saliency map over the image, fixations numbered). "
        "A video is one sequence; its files go to DIR/<stem>/frame_NNNNNN_{saliency,surprise}.tiff. A folder as INPUT "
        "is every image in it, in name order. A camera (camera:N) is a video without an end: its files go to "
        "DIR/camera:N/ as it delivers frames, and one that stops delivering is an error.\n"
        "For benchmarks, --flat writes one map per input, DIR/<stem>.<ext> (a video's DIR/<stem>_NNNNNN.<ext>), and "
        "nothing else, at the input's size unless --size map; --format chooses tiff or npy (float32) or png (8-bit, "
        "scaled to the map's maximum); --blur and --center-bias post-process the saliency map (docs/evaluation.md).\n"
        "Each image or frame prints one JSON line on stdout: input, frame (from 0), width, height, map_width, "
        "map_height, fixations [{x, y, value}] and surprise_peak {x, y, bits} (null for an image and a video's "
        "first frame); positions in input pixels. --peer spectral_residual writes OpenCV's spectral residual map "
        "(at the input's size) instead of saccade's, for a comparison in the same run.\n"
        "With model goncalves (--config) the fovea's maps instead: an image's fovea_saliency.tiff (S, float32, the "
        "levels' size x size cells stacked, level 0 on top; with --flat S over the image), disparity.tiff (D, with "
        "--right) and heatmap.png (S less its minimum, each level over its window); a video's "
        "frame_NNNNNN_{fovea_saliency,disparity}.tiff. Its JSON line has model, levels, size, stereo and fixations "
        "[{x, y, value, level}]: the regions of interest, --fixations shifts of attention over an image, one a video "
        "frame (the fovea follows them).\n"
        "A single input that fails is one line on stderr and exit status 2. Of several, each that fails is reported "
        "on stderr as it is met, the others are still written, and the exit status is 2 at the end.");
    add_saliency_options(*command, *options);
    command->callback([options] { run_saliency(*options); });
}

}  // namespace saccade::cli
