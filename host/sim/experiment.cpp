// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/experiment.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "saccade/attention/aruco_detector.hpp"
#include "saccade/error.hpp"

namespace saccade {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double pan_limit = 1.6;    // radians the head turns at most either side of the base's heading
constexpr int fruitless_limit = 3;   // FOAs without the target before the head looks elsewhere
constexpr int ior_radius = 56;       // pixels around an inspected direction in the attention map
constexpr int look_back_frames = 40; // after a loss, frames the head keeps looking where the target was

// The camera's pose as the controller takes it: camera to world (the task frame) coordinates.
Eigen::Isometry3d camera_to_world(const CameraPose& pose) {
    Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
    transform.linear().col(0) = Eigen::Vector3d(pose.right.x, pose.right.y, pose.right.z);
    transform.linear().col(1) = Eigen::Vector3d(pose.down.x, pose.down.y, pose.down.z);
    transform.linear().col(2) = Eigen::Vector3d(pose.forward.x, pose.forward.y, pose.forward.z);
    transform.translation() = Eigen::Vector3d(pose.centre.x, pose.centre.y, pose.centre.z);
    return transform;
}

double milliseconds(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to) {
    return std::chrono::duration<double, std::milli>(to - from).count();
}

std::vector<TaskTarget> signs_task(const SimulatedWorld& world, const PinholeCamera& camera, int experiment) {
    const ArucoDetectorConfig aruco{"DICT_4X4_50", world.marker_length(), camera};
    std::vector<TaskTarget> task;
    for (const Sign& sign : world.signs()) {
        if (experiment == 1 && sign.marker_id != 2) continue;  // experiment 1: one sign
        task.push_back({"sign " + std::to_string(sign.marker_id), std::make_shared<ArucoDetector>(aruco), sign.marker_id});
    }
    return task;
}

// The host's defaults, but a top-down window with room for the white quiet zone that ArUco needs
// around a marker, and for the sign to move in while the head follows it.
HostConfig signs_host_config(HostConfig host) {
    host.foa.margin = std::max(host.foa.margin, 0.75f);
    return host;
}

ExperimentConfig checked(const ExperimentConfig& config) {
    if (config.experiment != 1 && config.experiment != 2)
        throw Error("experiment " + std::to_string(config.experiment) + " does not exist: 1 or 2 expected");
    if (config.max_frames < 1) throw Error("the experiment needs max_frames >= 1");
    if (config.ior_frames < 0) throw Error("the experiment needs ior_frames >= 0");
    if (!(config.fps > 0)) throw Error("the experiment needs fps > 0");
    if (!(config.head_jitter >= 0)) throw Error("the experiment needs head_jitter >= 0 radians");
    if (!(config.localisation_noise >= 0)) throw Error("the experiment needs localisation_noise >= 0 metres");
    return config;
}

}  // namespace

Experiment::Experiment(const ExperimentConfig& config)
    : config_(checked(config)),
      world_(WorldConfig{.seed = config.seed}),
      pipeline_(Config{}, config.backend, config.pipeline_options),
      controller_(signs_host_config(config.host), signs_task(world_, camera_, config.experiment)),
      noise_random_(config.seed) {}

glm::dvec3 Experiment::direction_of(cv::Point2d pixel) const { return direction_through(robot_.camera(), camera_, pixel); }

glm::dvec3 Experiment::in_world(const cv::Vec3d& camera_point) const {
    return robot_.camera().to_world({camera_point[0], camera_point[1], camera_point[2]});
}

std::pair<double, double> Experiment::head_angles_towards(cv::Point2d pixel) const {
    return head_angles_along(robot_, direction_of(pixel));
}

void Experiment::inspected_here(const cv::Rect& foa) {
    inspected_.push_back({glm::normalize(direction_of((foa.tl() + foa.br()) * 0.5)), frame_index_});
}

// IOR in the world's 3-D space: the directions inspected from here in the last ior_frames frames
// are dark in the attention map, wherever the head turned since. They are forgotten after that:
// a sign hidden by a passer-by when its direction was inspected is seen again later.
cv::Mat Experiment::inhibit_inspected(const cv::Mat& map) const {
    cv::Mat inhibited = map.clone();
    const CameraPose pose = robot_.camera();
    const double scale = static_cast<double>(map.cols) / camera_.size.width;
    for (const auto& [direction, frame] : inspected_) {
        cv::Point2d pixel;
        if (frame_index_ - frame > config_.ior_frames || !project(pose, camera_, pose.centre + 5.0 * direction, pixel)) continue;
        cv::circle(inhibited, pixel * scale, cvRound(ior_radius * scale), cv::Scalar(0), cv::FILLED);
    }
    return inhibited;
}

bool Experiment::step() {
    const double time = frame_index_ / config_.fps;
    const auto started = std::chrono::steady_clock::now();
    std::normal_distribution<double> jitter(0.0, config_.head_jitter);
    RobotState jittered = robot_;
    jittered.pan += jitter(noise_random_);
    jittered.tilt += jitter(noise_random_);
    render(world_.scene_at(time), jittered.camera(), camera_, frame_);
    const auto rendered = std::chrono::steady_clock::now();
    if (moved_) pipeline_.reset();  // LS compares frames of one view: the beliefs of the last are void
    Maps maps = pipeline_.process(frame_);  // headers only: the pipeline keeps the buffers
    maps.surprise = inhibit_inspected(maps.surprise);
    maps.saliency = inhibit_inspected(maps.saliency);
    const auto maps_done = std::chrono::steady_clock::now();
    const bool operation_done = operation_ == Operation::done;
    std::normal_distribution<double> localisation(0.0, config_.localisation_noise);
    Eigen::Isometry3d told_pose = camera_to_world(robot_.camera());
    told_pose.translation() += Eigen::Vector3d(localisation(noise_random_), localisation(noise_random_), 0.0);
    const FrameContext context{.view_moved = moved_,
                               .operation_done = operation_done,
                               .looking_beside = operation_ == Operation::looking,
                               .camera_pose = told_pose};
    const Decision decision = controller_.step(frame_, maps, context);
    record_ = to_record(decision, context, frame_index_, controller_);
    record_.ms = decision.ms;  // "host", as the controller measured it
    record_.ms["render"] = milliseconds(started, rendered);
    record_.ms["maps"] = milliseconds(rendered, maps_done);

    if (decision.estimate) last_estimate_ = glm::dvec3((*decision.estimate)[0], (*decision.estimate)[1], (*decision.estimate)[2]);
    react(decision, operation_done, maps.saliency);
    const bool head_moved = head_.step(robot_, 1 / config_.fps, config_.limits);
    const bool base_moved = base_.step(robot_, 1 / config_.fps, config_.limits);
    moved_ = head_moved || base_moved;
    if (base_moved) inspected_.clear();  // directions seen from elsewhere say nothing here
    ++frame_index_;
    if (decision.state == State::BU_e && !reached_.empty() && !base_.busy()) ++explored_;
    // Experiment 2 ends with its last sign, as the paper's did; experiment 1 explores on the way back.
    const bool over = config_.experiment == 2 ? decision.state == State::BU_e : explored_ >= config_.explore_frames;
    return frame_index_ < config_.max_frames && !over;
}

void Experiment::react(const Decision& decision, bool operation_done, const cv::Mat& saliency) {
    for (const TransitionEvent& e : decision.transitions) {
        // A target lost (t2 in operation, tb in observation): the search looks first where it was.
        if ((e.name == Transition::t2 && !operation_done) || e.name == Transition::tb) lost_ = Lost{last_estimate_, frame_index_};
        if (e.name == Transition::bt) lost_.reset();
        if (e.name == Transition::t2) {
            if (operation_done) reached_.push_back(controller_.task()[e.target].name);
            operation_ = Operation::none;
            base_.stop();  // an approach whose target was lost ends here
            inspected_.clear();
            fruitless_ = 0;  // experiment 2: the search for the next sign starts from this view
        }
        if (e.name == Transition::bt) head_.stop();  // hold still: repeated views make the observation certain
        if (e.name == Transition::b1 && config_.experiment == 1) {  // done: explore on the way back
            base_.turn(pi);
            base_.drive(std::hypot(robot_.x - 1.0, robot_.y));
        }
    }
    switch (decision.state) {
        case State::BU_s: search(decision); break;
        case State::TD_s: break;
        case State::TD_o:
            // The look ends where the head has stopped, after L frames at most (so that the target
            // is not taken for lost), or holds still where the next target came into the window:
            // the operation is done, and the next frame hands over.
            if (operation_ == Operation::looking &&
                (decision.next_detection || !moved_ || ++looked_ >= config_.host.switching.L)) {
                head_.stop();
                operation_ = Operation::done;
            }
            if (operation_ == Operation::approaching && !base_.busy()) look_beside(*decision.foa, saliency);
            if (!decision.detection || operation_ == Operation::looking || operation_ == Operation::done) break;
            if (operation_ == Operation::none) approach(*decision.detection);
            if (config_.experiment == 2 && !occlusion_scripted_ && record_.target == "sign 2") occlude(*decision.detection);
            // The head follows the sign, slowly enough that it stays in the top-down window.
            head_.follow(head_angles_towards((decision.detection->box.tl() + decision.detection->box.br()) * 0.5).first,
                         robot_.tilt);
            break;
        case State::BU_e: explore(decision); break;
    }
}

// Experiment 2's occlusion: as the robot starts towards the second sign, the person walks from
// 0.9 m aside to half a metre in front of it, stands there for 1 s and walks on 2 m beyond. The
// sign is hidden for about 2 s, longer than L frames (so it is lost in TD_o), as long as in the
// paper's run (lost at frame 111, found again at 127). The robot stops short of the person.
void Experiment::occlude(const Detection& detection) {
    if (!detection.position) return;
    const glm::dvec3 sign = in_world(*detection.position), camera = robot_.camera().centre;
    const glm::dvec3 towards_robot = glm::normalize(glm::dvec3(camera.x - sign.x, camera.y - sign.y, 0.0));
    const glm::dvec3 in_front = sign + 0.5 * towards_robot;
    const glm::dvec3 across = glm::cross(towards_robot, glm::dvec3(0, 0, 1));
    world_.walk_person(in_front - 0.9 * across, in_front, in_front + 2.0 * across, frame_index_ / config_.fps, 1.0);
    occlusion_scripted_ = true;
}

// BU_s: the detector looked in the FOA and found nothing: remember the direction, and after a
// few such FOAs (or with nothing salient left) turn the head towards the FOA. For a while after
// a loss the head keeps looking where the target was (its track's last estimate in the world),
// and remembers none of the FOAs there: the target is most likely still there, behind whatever
// hid it, and the FOAs come back to it once it is seen again.
void Experiment::search(const Decision& decision) {
    if (decision.detection || moved_) return;
    if (lost_ && frame_index_ - lost_->frame <= look_back_frames) {
        const auto [pan, tilt] = head_angles_along(robot_, lost_->where - robot_.camera().centre);
        head_.look_at(std::remainder(pan, 2 * pi), tilt);
        return;
    }
    if (decision.foa) inspected_here(*decision.foa);
    if (++fruitless_ < fruitless_limit && decision.foa) return;
    fruitless_ = 0;
    turn_towards(decision.foa);
}

// The head turns as far as it can to the side of the FOA, the most salient or surprising
// direction left in view: what lies beyond it comes into view, and while the head turns the FOAs
// come from S and the detector runs in each. At the end of its range it turns back the other way.
void Experiment::turn_towards(const std::optional<cv::Rect>& foa) {
    double side = foa ? (head_angles_towards((foa->tl() + foa->br()) * 0.5).first > robot_.pan ? 1.0 : -1.0) : -scan_side_;
    if (std::abs(robot_.pan - side * pan_limit) < 0.05) side = -side;
    scan_side_ = side;
    head_.look_at(side * pan_limit, 0.0);
}

// TD_o: turn the base towards the sign and drive to approach_distance in front of it. The head
// keeps its direction as the base turns under it, so the sign stays in view and the head ends
// straight ahead.
void Experiment::approach(const Detection& detection) {
    if (!detection.position) return;
    const glm::dvec3 sign = in_world(*detection.position);
    const double bearing = std::atan2(sign.y - robot_.y, sign.x - robot_.x);
    const double turn = std::remainder(bearing - robot_.heading, 2 * pi);
    base_.turn(turn);
    base_.drive(std::max(0.0, std::hypot(sign.x - robot_.x, sign.y - robot_.y) - config_.approach_distance));
    operation_ = Operation::approaching;
}

// TD_o, at the target: where the task has a next target, the head turns so that the most salient
// direction in view outside the target's window comes into that window, as the paper's robot
// "turned its head ... to the right side" after reaching its first sign and found the second in
// the first one's window. The window stays where the target was in the image (looking_beside),
// and the next target's detector runs in it.
void Experiment::look_beside(const cv::Rect& window, const cv::Mat& saliency) {
    if (*controller_.machine().target() + 1 == controller_.task().size()) {
        operation_ = Operation::done;
        return;
    }
    cv::Mat outside = saliency.clone();
    const double scale = static_cast<double>(saliency.cols) / camera_.size.width;
    outside(cv::Rect(cv::Point(window.tl() * scale), cv::Point(window.br() * scale)) & cv::Rect({}, saliency.size())).setTo(0);
    cv::Point peak;
    cv::minMaxLoc(outside, nullptr, nullptr, nullptr, &peak);
    const double turn = head_angles_towards((cv::Point2d(peak) + cv::Point2d(0.5, 0.5)) / scale).first -
                        head_angles_towards((window.tl() + window.br()) * 0.5).first;
    head_.look_at(std::clamp(robot_.pan + turn, -pan_limit, pan_limit), robot_.tilt);
    operation_ = Operation::looking;
    looked_ = 0;
}

// BU_e: the robot only looks: the head follows the FOA, inspected directions are not revisited.
void Experiment::explore(const Decision& decision) {
    if (!decision.foa || moved_) return;
    inspected_here(*decision.foa);
    const auto [pan, tilt] = head_angles_towards((decision.foa->tl() + decision.foa->br()) * 0.5);
    head_.look_at(std::clamp(pan, -1.4, 1.4), std::clamp(tilt, -0.3, 0.3));
}

}  // namespace saccade
