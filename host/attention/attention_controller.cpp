// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/attention_controller.hpp"

#include <chrono>
#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "saccade/error.hpp"

namespace saccade {
namespace {

const HostConfig& validated(const HostConfig& config) {
    validate(config);
    return config;
}

Task names_of(const std::vector<TaskTarget>& targets, const std::string& where) {
    Task names;
    for (const TaskTarget& target : targets) {
        if (!target.detector) throw Error(where + ": target '" + target.name + "' has no detector");
        names.push_back(target.name);
    }
    return names;
}

struct Measurement {
    Eigen::VectorXd z;
    Eigen::MatrixXd R;
};

// What the Kalman filter measures: the 3-D position where the detector knows it, in the task
// frame where the camera pose is known; else the box's centre and its scale √(width·height),
// which grows as the target comes nearer. R is the detector's covariance where it gives one, else
// σ_m² I; mapped by a pose, it gains the pose's orientation noise across the line of sight, turns
// with the position and gains the pose's position noise.
Measurement measurement(const Detection& detection, const std::optional<Eigen::Isometry3d>& camera_pose,
                        const TrackingConfig& tracking) {
    if (!detection.position) {
        const cv::Rect& b = detection.box;
        return {Eigen::Vector3d(b.x + b.width / 2.0, b.y + b.height / 2.0, std::sqrt(double(b.area()))),
                measurement_covariance(tracking.image, 3)};
    }
    const cv::Vec3d& p = *detection.position;
    Eigen::Vector3d z(p[0], p[1], p[2]);
    Eigen::Matrix3d R = detection.position_covariance
                            ? Eigen::Matrix3d(Eigen::Matrix<double, 3, 3, Eigen::RowMajor>(detection.position_covariance->val))
                            : Eigen::Matrix3d(measurement_covariance(tracking.space, 3));
    if (!camera_pose) return {z, R};
    const double across = z.norm() * tracking.orientation_sigma;
    const Eigen::Vector3d u = z.normalized();  // the line of sight
    R += across * across * (Eigen::Matrix3d::Identity() - u * u.transpose());
    const Eigen::Matrix3d rotation = camera_pose->linear();
    const double position = tracking.position_sigma;
    return {*camera_pose * z, rotation * R * rotation.transpose() + position * position * Eigen::Matrix3d::Identity()};
}

// LS compares frames of one view (the paper: "two consecutive input images without interframe
// motion"); across a motion of the camera it would measure the change of viewpoint, so where the
// view moved the FOA comes from S. So it does where nothing changed: LS then has no peak.
const cv::Mat& attention_map(const Maps& maps, const FoaConfig& config, bool view_moved) {
    if (config.map == AttentionMap::saliency || view_moved) return maps.saliency;
    double peak = 0;
    cv::minMaxLoc(maps.surprise, nullptr, &peak);
    return peak >= config.surprise_floor ? maps.surprise : maps.saliency;
}

}  // namespace

AttentionController::AttentionController(const HostConfig& config, std::vector<TaskTarget> task)
    : config_(validated(config)),
      task_(std::move(task)),
      machine_(config.switching, names_of(task_, "attention controller")),
      selector_(config.foa),
      tracker_(config.tracking.image) {}

// The target's own detection in the FOA: of its detector's detections, the surest one with the
// target's identity.
std::optional<Detection> AttentionController::detect(std::size_t target, const cv::Mat& frame,
                                                     const cv::Rect& foa) const {
    std::optional<Detection> best;
    for (const Detection& d : task_[target].detector->detect(frame, foa))
        if (d.identity == task_[target].identity && (!best || d.score > best->score)) best = d;
    return best;
}

double AttentionController::track(const Detection& detection, const std::optional<Eigen::Isometry3d>& camera_pose) {
    // Estimates in the task frame and in the camera's cannot be fused.
    const bool in_task_frame = detection.position && camera_pose;
    if (tracker_.tracking() && in_task_frame != tracked_in_task_frame_) tracker_.reset();
    // A detector gives depth always or never, so the kind of the first detection decides.
    if (!tracker_.tracking()) {
        tracker_ = Tracker(detection.position ? config_.tracking.space : config_.tracking.image);
        tracked_in_task_frame_ = in_task_frame;
    }
    last_box_ = detection.box;
    const Measurement m = measurement(detection, camera_pose, config_.tracking);
    return tracker_.observe(m.z, m.R);
}

AttentionController::AttentionController(const HostConfig& config, std::vector<TaskTarget> task, Pipeline pipeline)
    : AttentionController(config, std::move(task)) {
    pipeline_.emplace(std::move(pipeline));
}

Decision AttentionController::step(const cv::Mat& frame, const FrameContext& context) {
    if (!pipeline_) throw Error("attention controller: step(frame) needs a controller made with its pipeline");
    const auto start = std::chrono::steady_clock::now();
    if (context.view_moved) pipeline_->reset();  // the beliefs were of the old view
    const Maps& maps = pipeline_->process(frame);
    const double maps_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    Decision decision = step(frame, maps, context);
    decision.ms["maps"] = maps_ms;
    return decision;
}

Decision AttentionController::step(const cv::Mat& frame, const Maps& maps, const FrameContext& context) {
    const auto start = std::chrono::steady_clock::now();
    if (frame.size() != maps.input_size)
        throw Error("attention controller: the frame is not the one the maps come from");
    FrameInput input;
    input.operation_done = context.operation_done;
    if (context.new_task)
        input.new_task = names_of(*context.new_task, "attention controller, frame " + std::to_string(machine_.frame()));
    machine_.check(input);  // before anything changes
    if (context.view_moved) selector_.view_moved();

    Decision decision;
    decision.frame = machine_.frame();
    const State state = machine_.state();
    if (state == State::BU_e || state == State::BU_s) {
        if (const auto region = selector_.next(attention_map(maps, config_.foa, context.view_moved), frame.size()))
            decision.foa = region->box;
        // In BU_e the robot only looks: no task, nothing to detect.
        if (state == State::BU_s && decision.foa) decision.detection = detect(*machine_.target(), frame, *decision.foa);
    } else {
        const std::size_t target = *machine_.target();
        decision.foa = top_down_foa(*last_box_, frame.size(), config_.foa);
        if (!context.looking_beside) decision.detection = detect(target, frame, *decision.foa);
        // The next target may be in the window at the operation's end, or come into it while the
        // robot looks beside the target (as the paper's robot turned its head after its first sign).
        if (state == State::TD_o && (context.operation_done || context.looking_beside) && target + 1 < task_.size())
            decision.next_detection = detect(target + 1, frame, *decision.foa);
    }

    if (decision.detection) {
        decision.uncertainty_bits = track(*decision.detection, context.camera_pose);
        input.target_detected = true;
        input.uncertainty_bits = decision.uncertainty_bits;
    } else {
        tracker_.coast();
    }
    input.next_target_visible = decision.next_detection.has_value();

    decision.transitions = machine_.step(input);
    for (const TransitionEvent& event : decision.transitions) {
        if (event.name == Transition::b2) task_ = *context.new_task;
        // The target is done, lost in operation or given up: its track ends.
        if (event.name == Transition::t2 || event.name == Transition::tb) {
            tracker_.reset();
            last_box_.reset();
        }
        // The hand-over (t2 then bt in one frame): the next target, now the current one, starts
        // its track from this view.
        if (event.name == Transition::bt && decision.next_detection) {
            decision.detection = decision.next_detection;
            decision.uncertainty_bits = track(*decision.detection, context.camera_pose);
        }
    }
    selector_.decay();
    decision.state = machine_.state();
    if (tracker_.tracking()) {
        const Eigen::VectorXd& mean = tracker_.belief().mean;
        decision.estimate = mean.head(mean.size() / 2);  // [position; velocity]: the position
    }
    decision.ms["host"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return decision;
}

}  // namespace saccade
