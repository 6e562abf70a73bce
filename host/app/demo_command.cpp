// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/demo_command.hpp"

#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "app/cli_support.hpp"
#include "app/demo_learning.hpp"
#include "app/fovea_run_outputs.hpp"
#include "app/run_outputs.hpp"
#include "saccade/saccade.hpp"
#include "sim/experiment.hpp"
#include "sim/fovea_demo.hpp"

namespace saccade::cli {

namespace {

struct DemoOptions {
    std::string model = "itti";
    std::string behaviour = "monitor";  // model goncalves
    int sign = 1;                       // model goncalves, behaviour search or reach
    LearningOptions learning;           // model goncalves
    int experiment = 2;
    std::string out = "saccade-out";
    BackendOptions backend;
    unsigned seed = 1;
    int frames = 600;
    bool quiet = false;
};

// A frame of the simulated world's loop as the fovea's outputs take it: the head and what the
// fixation met are the world's own.
FoveaFrameRecord frame_record(const FoveaDemoRecord& r) {
    FoveaFrameRecord record{.frame = r.frame, .behaviour = r.behaviour, .fovea_centre = r.fovea_centre, .weights = r.weights,
                            .fixation = r.fixation};
    record.extra["time"] = r.time;  // simulated seconds
    record.extra["head"] = {{"pan", r.pan}, {"tilt", r.tilt}, {"still", r.head_still}};
    if (r.attended()) record.fixated = r.fixated, record.direction = r.fixated_direction;
    if (r.found) record.extra["found"] = true;
    record.visited_out_of_view = r.look && !r.look->unseen;
    if (r.look) {  // the environment map's choice out of view instead of a region in view
        nlohmann::ordered_json look{{"pan", r.look->pan}, {"tilt", r.look->tilt}, {"unseen", r.look->unseen}, {"saliency", r.look->saliency}};
        if (!r.look->unseen) look["fixated"] = r.fixated, look["direction"] = {r.fixated_direction.x, r.fixated_direction.y, r.fixated_direction.z};
        record.extra["look"] = look;
    }
    return record;
}

// avoid's obstacle: the person walks up to the robot and stops this far in front of it (metres).
constexpr double avoided_at = 1.5;

// The second paper's control loop: the fovea moves the head, the behaviour sets the weights.
void run_fovea_demo(const DemoOptions& options) {
    const Profile behaviour = parse_profile(options.behaviour);
    nlohmann::ordered_json about{{"model", "goncalves"}, {"behaviour", options.behaviour}, {"world_seed", options.seed}};
    std::optional<TaskWeights> weights;  // the profile's without a policy
    if (options.learning.episodes > 0 || !options.learning.policy_file.empty()) {
        const LearnedWeights learned = learned_weights(options.learning, behaviour, options.seed, options.out, options.backend.parsed(),
                                                       options.backend.pipeline_options());
        weights = learned.weights;
        about["learning"] = learned.summary;
    }
    const FoveaDemoConfig config{.behaviour = behaviour, .weights = weights, .seed = options.seed, .max_frames = options.frames,
                                 .target_sign = options.sign, .reached_sign = options.sign,
                                 .person_stops_at = behaviour == Profile::avoid ? avoided_at : 0, .backend = options.backend.parsed(),
                                 .pipeline_options = options.backend.pipeline_options()};
    about["stereo_baseline_m"] = config.baseline;
    if (behaviour == Profile::search) about["found"] = nullptr;  // until the search confirms its sign
    FoveaDemo demo(config);
    NoticeLine notice;
    notice.show(demo.pipeline_notice());
    FoveaRunOutputs outputs(options.out, demo.fps(), about);
    ProgressLine progress(options.behaviour, options.frames, options.quiet);
    outputs.record([&] {
        while (demo.step()) {
            notice.show(demo.pipeline_notice());
            if (demo.record().found)  // before the frame's outputs, which may fail
                outputs.note("found", {{"sign", options.sign}, {"frame", demo.found()->frame}, {"regions_attended", demo.found()->regions_attended}});
            outputs.add(frame_record(demo.record()), demo.maps().windows, demo.frame());
            progress.show(demo.record().frame + 1, demo.record().fixation ? demo.record().fixated : "");
        }
    });
}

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
    CLI::App* command = app.add_subcommand(
        "demo", "Run the main paper's experiment 1 or 2, or the second paper's fovea (--model goncalves), in the built-in simulated world");
    command->footer(
        "Experiment 1: find sign 2, approach it to 1 m, then explore (turn 180 degrees and drive back). "
        "Experiment 2: signs 1, 2 and 3 one after another, the head turned away to search after each, a person "
        "walking in front of sign 2. Writes the outputs of `saccade run` to DIR: timeline.jsonl, summary.json, "
        "timeline.png, the annotated video and contact_sheet.png. The same seed gives the same timeline.\n"
        "--model goncalves: the goncalves model's fovea on a stereo head (the right camera 0.12 m to the left "
        "one's right) chooses a region of interest, the head turns to bring it to the fovea centre and stays still for "
        "two frames (the difference fovea M needs two frames of one view), and the next region is chosen; T and E are "
        "kept in world directions, and --behaviour's profile sets the weights (search: weighted by a model of sign "
        "--sign, from a view of it, and ended where that sign's marker is confirmed at the fovea). monitor and search keep an attentional map of the environment, so that a region "
        "out of view competes with the view (the head looks over its reach first); reach starts on sign --sign, which "
        "the hand touches (H); with avoid, the person walks up to the robot and stops 1.5 m in front of it. Writes "
        "timeline.jsonl (frame, time, behaviour, head, fovea, fixation, weights), "
        "summary.json, timeline.png, the annotated video (the fovea's windows drawn) and contact_sheet.png.");
    command->add_option("--model", options->model, "itti (the main paper's experiments) or goncalves (the fovea)")
        ->check(CLI::IsMember({"itti", "goncalves"}))
        ->capture_default_str();
    command->add_option("--behaviour", options->behaviour, "model goncalves: monitor, search, reach or avoid")
        ->check(CLI::IsMember({"monitor", "search", "reach", "avoid"}))
        ->capture_default_str();
    command->add_option("--sign", options->sign,
                        "model goncalves, --behaviour search: the sign (1, 2 or 3) searched for, which ends the search where its marker is confirmed; reach: the sign reached")
        ->check(CLI::IsMember({1, 2, 3}))
        ->capture_default_str();
    command->add_option("--learn", options->learning.episodes,
                        "model goncalves: learn the behaviour's weights by Q-learning on N views of the world first, save the "
                        "policy to DIR/policy.json and run with it")
        ->type_name("N")
        ->check(at_least(1));
    command->add_option("--policy", options->learning.policy_file, "model goncalves: run with the weights of a policy that --learn saved")
        ->type_name("FILE")
        ->excludes("--learn");
    command->add_option("--held-out", options->learning.held_out,
                        "with --learn or --policy: the worlds (seeds S+1 ... S+N, 10 views each) on which the summary compares the "
                        "policy's fixations to find a sign with those of uniform weights")
        ->type_name("N")
        ->check(at_least(1))
        ->capture_default_str();
    command->add_option("--experiment", options->experiment, "model itti: 1 or 2")->check(CLI::IsMember({1, 2}))->capture_default_str();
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
    command->callback([options, command] {
        const bool goncalves = options->model == "goncalves";
        if (goncalves && command->count("--experiment"))
            throw CLI::ValidationError("--experiment", "is for model itti; model goncalves runs --behaviour");
        if (!goncalves && (command->count("--behaviour") || command->count("--sign") || command->count("--learn") ||
                           command->count("--policy") || command->count("--held-out")))
            throw CLI::ValidationError("--behaviour/--sign/--learn/--policy/--held-out", "are for --model goncalves");
        if (goncalves) run_fovea_demo(*options);
        else run_demo(*options);
    });
}

}  // namespace saccade::cli
