#include "run_command.hpp"

#include <chrono>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "attention_controller.hpp"
#include "cli_support.hpp"
#include "frame_source.hpp"
#include "run_outputs.hpp"
#include "saccade/saccade.hpp"
#include "task_file.hpp"

namespace saccade::cli {

namespace {

struct RunOptions {
    std::string input, task, out, config_file;
    BackendOptions backend;
    long max_frames = 0;  // 0: all
    bool quiet = false;
};

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The controller over every frame of the input. On plain video no robot acts: an operation is
// done after the task's operation_frames frames in TD_o, and the view never moves.
class Run {
public:
    explicit Run(const RunOptions& options)
        : options_(options),
          task_(load_task(options.task)),
          controller_(task_.host, make_task(task_, options.task),
                      Pipeline(cli::load_itti_config(options.config_file, "run"),
                               options.backend.parsed(), options.backend.pipeline_options())),
          source_(options.input),
          outputs_(options.out, task_.host.switching.uncertainty_threshold, 25.0) {}

    void go() {
        notice_.show(controller_.pipeline_notice());
        outputs_.record(
            [&] {
                loop();
                if (!stopped_early_) source_.check_complete();
            },
            [&] { return reached_; });
    }

private:
    void loop() {
        const long total = options_.max_frames > 0 && (source_.declared_frames() <= 0 || options_.max_frames < source_.declared_frames())
                               ? options_.max_frames : source_.declared_frames();
        ProgressLine progress(std::filesystem::path(options_.input).filename().string(), total, options_.quiet);
        const auto started = std::chrono::steady_clock::now();
        cv::Mat frame;
        for (long i = 0; options_.max_frames == 0 || i < options_.max_frames; ++i) {
            auto t = std::chrono::steady_clock::now();
            if (!source_.read(frame)) break;
            const double decode_ms = milliseconds_since(t);
            const FrameContext context{.operation_done = frames_operating_ >= task_.operation_frames};
            const Decision decision = controller_.step(frame, context);
            notice_.show(controller_.pipeline_notice());
            FrameRecord record = to_record(decision, i, controller_);
            record.ms = decision.ms;
            record.ms["decode"] = decode_ms;
            note_progress(decision, context);
            outputs_.add(record, frame);
            const double fps = (i + 1) / (milliseconds_since(started) / 1000.0);
            progress.show(i + 1, fmt::format("{:.1f} fps {}", fps, to_string(decision.state)));
        }
        stopped_early_ = options_.max_frames > 0 && source_.frames_read() >= options_.max_frames;
    }

    void note_progress(const Decision& decision, const FrameContext& context) {
        for (const TransitionEvent& e : decision.transitions)
            if (e.name == Transition::t2 && context.operation_done) reached_.push_back(controller_.task()[e.target].name);
        frames_operating_ = decision.state == State::TD_o ? frames_operating_ + 1 : 0;
    }

    const RunOptions& options_;
    TaskFile task_;
    AttentionController controller_;
    FrameSource source_;
    RunOutputs outputs_;
    NoticeLine notice_;
    std::vector<std::string> reached_;
    int frames_operating_ = 0;
    bool stopped_early_ = false;
};

}  // namespace

void add_run_command(CLI::App& app) {
    auto options = std::make_shared<RunOptions>();
    CLI::App* command = app.add_subcommand("run", "Run the attention controller (FOA, detection, tracking, switching) over a video");
    command->footer(
        "Writes to DIR: timeline.jsonl (one line a frame: frame, mode, state, foa, target, detections, "
        "uncertainty_bits, transitions, ms), summary.json, timeline.png, the annotated video (annotated.mp4, or "
        ".avi where MP4 cannot be written) and contact_sheet.png. examples/tasks/ holds task files.\n"
        "An error (unreadable input, a bad task file, a video that breaks off) is one line on stderr and exit "
        "status 2; the outputs of the frames before it are finished and kept.");
    command->add_option("--input", options->input,
                        "a video file, a folder of images (in name order) or camera:N (stop it with --max-frames or Ctrl-C)")
        ->type_name("VIDEO|IMAGE_DIR|camera:N")
        ->required();
    command->add_option("--task", options->task, "the task file: targets, their detectors, the host's settings")
        ->type_name("TASK.yaml")
        ->required();
    command->add_option("--out", options->out, "the folder to write into (created if missing)")->type_name("DIR")->required();
    add_backend_options(*command, options->backend);
    command->add_option("--config", options->config_file, "a YAML configuration of the passes (default: built-in)")
        ->type_name("FILE");
    command->add_option("--max-frames", options->max_frames, "stop after N frames (0: all)")
        ->type_name("N")
        ->check(at_least(0));
    command->add_flag("--quiet", options->quiet, "no progress line on stderr");
    command->callback([options] { Run(*options).go(); });
}

}  // namespace saccade::cli
