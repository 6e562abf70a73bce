// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/run_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>

#include "app/run_session.hpp"

namespace saccade::cli {

void add_run_command(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand(
        "run", "Run the attention controller (FOA, detection, tracking, switching), or the goncalves model's fovea, over a video");
    command->footer(
        "Writes to DIR: timeline.jsonl (one line a frame: frame, mode, state, foa, target, detections, "
        "uncertainty_bits, transitions, ms), summary.json, timeline.png, the annotated video (annotated.mp4, or "
        ".avi where MP4 cannot be written) and contact_sheet.png. examples/tasks/ holds task files.\n"
        "With a --config of model goncalves, the goncalves model's fovea runs instead of the controller (no --task): the fovea "
        "follows its own fixations, each frame's centred on the region of interest of the frame before, weighted by the profile "
        "goncalves.profile; timeline.jsonl has frame, behaviour, fovea, fixation (x, y, level, saliency, region), weights and ms, "
        "and timeline.png shows the chosen region's S over the frames.\n"
        "An error (unreadable input, a bad task file, a video that breaks off, a camera that stops delivering) is one line on stderr and exit "
        "status 2; the outputs of the frames before it are finished and kept.");
    command->add_option("--input", options->input,
                        "a video file, a folder of images (in name order) or camera:N (stop it with --max-frames or Ctrl-C)")
        ->type_name("VIDEO|IMAGE_DIR|camera:N")
        ->required();
    command->add_option("--task", options->task,
                        "the task file: targets, their detectors, the host's settings (required for model itti; none for model goncalves)")
        ->type_name("TASK.yaml");
    command->add_option("--out", options->out, "the folder to write into (created if missing)")->type_name("DIR")->required();
    add_backend_options(*command, options->backend);
    command->add_option("--config", options->config_file, "a YAML configuration of the passes (default: built-in)")
        ->type_name("FILE");
    command->add_option("--max-frames", options->max_frames, "stop after N frames (0: all)")
        ->type_name("N")
        ->check(at_least(0));
    command->add_flag("--quiet", options->quiet, "no progress line on stderr");
    command->callback([options] { run_controller(*options, FrameSource(options->input)); });
}

}  // namespace saccade::cli
