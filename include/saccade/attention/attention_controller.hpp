// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstddef>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "saccade/attention/detector.hpp"
#include "saccade/attention/foa.hpp"
#include "saccade/attention/host_config.hpp"
#include "saccade/maps.hpp"
#include "saccade/pipeline.hpp"
#include "saccade/attention/state_machine.hpp"
#include "saccade/attention/tracker.hpp"

namespace saccade {

// One target of a task: its name, for the log, the detector that finds it and the identity its
// detections carry (the ArUco marker id, the cascade's configured identity).
struct TaskTarget {
    std::string name;
    std::shared_ptr<Detector> detector;
    int identity = 0;
};

// What the robot tells the controller about a frame.
struct FrameContext {
    // The camera moved since the last frame: IOR no longer applies, and LS, which compares two
    // frames of one view, does not either. The bottom-up FOA then comes from S, and an owned
    // pipeline forgets its surprise beliefs (Pipeline::reset()) before it makes this frame's maps;
    // a caller that brings its own maps resets its pipeline likewise.
    bool view_moved = false;
    bool operation_done = false;  // TD_o: the operation on the current target is finished
    // TD_o, before operation_done: the robot has turned the camera away from the target on
    // purpose, to look beside it for the task's next target. The window stays where the target
    // was, the current target is not looked for, and the next one is (Decision::next_detection).
    bool looking_beside = false;
    std::optional<std::vector<TaskTarget>> new_task;  // a task arrives (accepted in BU_e)
    // The camera's pose in the robot's task frame (camera to task coordinates) when this frame
    // was taken. With it a 3-D detection is tracked in the task frame, so that the robot's own
    // motion is no motion of the target. A track is in one frame: where the pose comes or goes
    // while a target is tracked (a world marker seen for the first time), its track starts again.
    std::optional<Eigen::Isometry3d> camera_pose;
};

// What the controller decided for a frame.
struct Decision {
    long frame = 0;                          // counting from 0, the controller's steps
    State state = State::BU_e;               // after this frame's transitions
    Mode mode() const { return mode_of(state); }
    std::optional<cv::Rect> foa;             // the region attended, input pixels
    std::optional<Detection> detection;      // the current target found in the FOA
    // TD_o: the task's next target found in the current one's window, looked for while the robot
    // looks beside the target and at the operation's end.
    std::optional<Detection> next_detection;
    // The observation uncertainty of that detection, bits (the first of a track: the KL from the
    // tracker's stated prior); NaN without a detection.
    double uncertainty_bits = std::numeric_limits<double>::quiet_NaN();
    // The current target's estimated position from its track: x, y, scale in pixels in the
    // image plane, or x, y, z in metres in the task frame (with a camera pose) or the camera
    // frame; none without a track.
    std::optional<Eigen::VectorXd> estimate;
    std::vector<TransitionEvent> transitions;
    std::map<std::string, double> ms;        // milliseconds of the stages: "maps" (when the controller ran them), "host"
};

// The host on top of the maps: per frame it picks the FOA for the attention state (bottom-up: the
// next region of the attention map; top-down: the window around the target), runs the current
// target's detector in it (not in BU_e, where the robot only looks), tracks the target, and
// steps the state machine. A track ends with the target (t2) or when it is given up (tb): a
// target found again starts a new one.
class AttentionController {
public:
    // Throws saccade::Error for an invalid configuration or a target without a detector.
    explicit AttentionController(const HostConfig& config, std::vector<TaskTarget> task = {});
    // The same, owning the pipeline that makes the maps of each frame.
    AttentionController(const HostConfig& config, std::vector<TaskTarget> task, Pipeline pipeline);

    // One frame through the owned pipeline and then the host. Throws saccade::Error without one.
    Decision step(const cv::Mat& frame, const FrameContext& context = {});
    // One frame: `frame` (BGR8) is what the detectors search, `maps` its maps (from a pipeline of
    // the caller's, perhaps edited: the simulated world darkens directions it has inspected).
    Decision step(const cv::Mat& frame, const Maps& maps, const FrameContext& context = {});
    // The owned pipeline's notice (why `auto` fell back to the CPU), empty without one.
    std::string pipeline_notice() const { return pipeline_ ? pipeline_->notice() : std::string(); }

    const StateMachine& machine() const { return machine_; }
    const std::vector<TaskTarget>& task() const { return task_; }

private:
    std::optional<Detection> detect(std::size_t target, const cv::Mat& frame, const cv::Rect& foa) const;
    // Starts or continues the current target's track; returns the uncertainty in bits.
    double track(const Detection& detection, const std::optional<Eigen::Isometry3d>& camera_pose);

    HostConfig config_;
    std::vector<TaskTarget> task_;
    StateMachine machine_;
    FoaSelector selector_;
    Tracker tracker_;
    bool tracked_in_task_frame_ = false;  // the track's estimates are in the task frame (a pose came with them)
    std::optional<cv::Rect> last_box_;  // the current target's last detection
    std::optional<Pipeline> pipeline_;
};

}  // namespace saccade
