// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "run_session.hpp"

#include <chrono>

#include <fmt/format.h>

#include "attention_controller.hpp"
#include "run_outputs.hpp"
#include "saccade/saccade.hpp"
#include "task_file.hpp"

namespace saccade::cli {

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The controller over every frame of the input. On plain video no robot acts: an operation is
// done after the task's operation_frames frames in TD_o, and the view never moves.
class Run {
public:
    Run(const RunOptions& options, FrameSource source)
        : options_(options),
          source_(std::move(source)),
          task_(load_task(options.task)),
          controller_(task_.host, make_task(task_, options.task),
                      Pipeline(cli::load_itti_config(options.config_file, "run"),
                               options.backend.parsed(), options.backend.pipeline_options())),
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
            progress.show(i + 1, to_string(decision.state));
        }
        stopped_early_ = options_.max_frames > 0 && source_.frames_read() >= options_.max_frames;
    }

    void note_progress(const Decision& decision, const FrameContext& context) {
        for (const TransitionEvent& e : decision.transitions)
            if (e.name == Transition::t2 && context.operation_done) reached_.push_back(controller_.task()[e.target].name);
        frames_operating_ = decision.state == State::TD_o ? frames_operating_ + 1 : 0;
    }

    const RunOptions& options_;
    FrameSource source_;
    TaskFile task_;
    AttentionController controller_;
    RunOutputs outputs_;
    NoticeLine notice_;
    std::vector<std::string> reached_;
    int frames_operating_ = 0;
    bool stopped_early_ = false;
};

}  // namespace

void run_controller(const RunOptions& options, FrameSource source) { Run(options, std::move(source)).go(); }

}  // namespace saccade::cli
