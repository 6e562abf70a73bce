// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/run_session.hpp"

#include <chrono>

#include <fmt/format.h>

#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/world_marker.hpp"
#include "app/fovea_run_session.hpp"
#include "app/run_outputs.hpp"
#include "saccade/saccade.hpp"
#include "saccade/attention/task_file.hpp"

namespace saccade::cli {

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The controller over every frame of the input. On plain video no robot acts: an operation is
// done after the task's operation_frames frames in TD_o. The camera's pose, and with it whether
// the view moved, comes from the task's world marker where it has one; else the view never moves.
class Run {
public:
    Run(const RunOptions& options, FrameSource source, const Config& config)
        : options_(options),
          source_(std::move(source)),
          task_(load_task(options.task)),
          controller_(task_.host, make_task(task_, options.task),
                      Pipeline(config, options.backend.parsed(), options.backend.pipeline_options())),
          outputs_(options.out, task_.host.switching.uncertainty_threshold, 25.0) {
        if (task_.world_marker) world_marker_.emplace(*task_.world_marker, *task_.camera);
    }

    void go() {
        notice_.show(controller_.pipeline_notice());
        outputs_.record([&] { for_each_frame(options_, source_, [&](long i, const cv::Mat& frame, double decode_ms) { return step(i, frame, decode_ms); }); },
                        [&] { return reached_; });
    }

private:
    std::string step(long i, const cv::Mat& frame, double decode_ms) {
        FrameContext context{.operation_done = frames_operating_ >= task_.operation_frames};
        locate_camera(frame, context);
        const Decision decision = controller_.step(frame, context);
        notice_.show(controller_.pipeline_notice());
        FrameRecord record = to_record(decision, context, i, controller_);
        record.ms = decision.ms;
        record.ms["decode"] = decode_ms;
        note_progress(decision, context);
        outputs_.add(record, frame);
        return to_string(decision.state);
    }

    // The camera's pose from the world marker, held while the marker is out of view (the camera is
    // then taken to be still), and whether the view moved: the marker's box against its box where
    // the view last counted as moved, so that a slow drift counts too.
    void locate_camera(const cv::Mat& frame, FrameContext& context) {
        if (!world_marker_) return;
        if (const auto seen = world_marker_->locate(frame)) {
            context.view_moved = still_box_ && view_moved(*still_box_, seen->box, task_.world_marker->still_pixels);
            if (!still_box_ || context.view_moved) still_box_ = seen->box;
            pose_ = seen->camera_pose;
        }
        context.camera_pose = pose_;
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
    std::optional<WorldMarker> world_marker_;
    std::optional<Eigen::Isometry3d> pose_;  // the camera's, from the world marker's last sighting
    std::optional<cv::Rect> still_box_;      // the world marker's box where the view last counted as moved
    std::vector<std::string> reached_;
    int frames_operating_ = 0;
};

}  // namespace

void for_each_frame(const RunOptions& options, FrameSource& source, const FrameStep& step) {
    const long total = options.max_frames > 0 && (source.declared_frames() <= 0 || options.max_frames < source.declared_frames())
                           ? options.max_frames : source.declared_frames();
    ProgressLine progress(std::filesystem::path(options.input).filename().string(), total, options.quiet);
    cv::Mat frame;
    for (long i = 0; options.max_frames == 0 || i < options.max_frames; ++i) {
        const auto t = std::chrono::steady_clock::now();
        if (!source.read(frame)) break;
        progress.show(i + 1, step(i, frame, milliseconds_since(t)));
    }
    if (!(options.max_frames > 0 && source.frames_read() >= options.max_frames)) source.check_complete();
}

void run_controller(const RunOptions& options, FrameSource source) {
    const Config config = options.config_file.empty() ? Config{} : load_config(options.config_file);
    if (config.model == Model::goncalves) return run_fovea(options, std::move(source), config);
    if (options.task.empty()) throw Error("run: --task is required for model itti (the attention controller's targets)");
    Run(options, std::move(source), config).go();
}

}  // namespace saccade::cli
