// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/demo_command.hpp"

#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/cli_support.hpp"
#include "app/run_outputs.hpp"
#include "saccade/saccade.hpp"
#include "sim/experiment.hpp"

namespace saccade::cli {

namespace {

struct DemoOptions {
    int experiment = 2;
    std::string out = "saccade-out";
    BackendOptions backend;
    unsigned seed = 1;
    int frames = 600;
    bool quiet = false;
};

void run_demo(const DemoOptions& options) {
    Experiment experiment({.experiment = options.experiment, .seed = options.seed, .max_frames = options.frames,
                           .backend = options.backend.parsed(), .pipeline_options = options.backend.pipeline_options()});
    NoticeLine notice;
    notice.show(experiment.pipeline_notice());
    RunOutputs outputs(options.out, HostConfig{}.switching.uncertainty_threshold, experiment.fps());
    ProgressLine progress("experiment " + std::to_string(options.experiment), options.frames, options.quiet);
    outputs.record(
        [&] {
            for (bool going = true; going;) {
                going = experiment.step();
                notice.show(experiment.pipeline_notice());
                outputs.add(experiment.record(), experiment.frame());
                progress.show(experiment.record().frame + 1, to_string(experiment.record().state));
            }
        },
        [&] { return experiment.targets_reached(); });
}

}  // namespace

void add_demo_command(CLI::App& app) {
    auto options = std::make_shared<DemoOptions>();
    CLI::App* command = app.add_subcommand("demo", "Run the main paper's experiment 1 or 2 in the built-in simulated world");
    command->footer(
        "Experiment 1: find sign 2, approach it to 1 m, then explore (turn 180 degrees and drive back). "
        "Experiment 2: signs 1, 2 and 3 one after another, the head turned away to search after each, a person "
        "walking in front of sign 2. Writes the outputs of `saccade run` to DIR: timeline.jsonl, summary.json, "
        "timeline.png, the annotated video and contact_sheet.png. The same seed gives the same timeline.");
    command->add_option("--experiment", options->experiment, "1 or 2")->check(CLI::IsMember({1, 2}))->capture_default_str();
    command->add_option("--out", options->out, "the folder to write into (created if missing)")
        ->type_name("DIR")
        ->capture_default_str();
    add_backend_options(*command, options->backend);
    command->add_option("--seed", options->seed, "places the world's distractors")->type_name("S")->capture_default_str();
    command->add_option("--frames", options->frames, "the most frames to run (the experiment may end sooner)")
        ->type_name("N")
        ->check(at_least(1))
        ->capture_default_str();
    command->add_flag("--quiet", options->quiet, "no progress line on stderr");
    command->callback([options] { run_demo(*options); });
}

}  // namespace saccade::cli
