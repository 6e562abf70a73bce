// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The main paper's experiments in the simulated world (its Sec. IV): the controller's decisions
// move the robot's head and base, and the world tells the controller whether the view moved and
// whether an operation is done.
//   1: find a sign, approach it to 1 m, then explore (BU_e): turn 180° and drive back.
//   2: three signs one after another; at each the head looks beside it, where the next may come
//      into its top-down window (the hand-over), and else searches towards the FOAs; a person
//      stands in front of the second sign while the robot approaches it (lost in TD_o, t2, and
//      found again where it was).
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <opencv2/core.hpp>

#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/frame_record.hpp"
#include "saccade/pipeline.hpp"
#include "sim/motion.hpp"
#include "sim/world.hpp"

namespace saccade {

struct ExperimentConfig {
    int experiment = 2;        // 1 or 2
    unsigned seed = 1;         // the world's
    int max_frames = 600;      // the run ends here at the latest
    double fps = 10;           // simulated frames per second
    Backend backend = Backend::cpu;
    PipelineOptions pipeline_options;
    HostConfig host;
    MotionLimits limits;
    double approach_distance = 1.0;  // metres in front of a sign where the operation ends
    int explore_frames = 30;         // experiment 1: frames of BU_e after the task and the way back before the run ends
    int ior_frames = 40;             // frames an inspected direction stays inhibited
    // σ of the head's pan and tilt, radians, about where the controller is told it points: the
    // encoders' and the vibration's noise of the simulated sensor, a new draw each frame (seeded
    // by `seed`). It makes repeated views of a still sign differ, as a real camera's do.
    double head_jitter = 3e-4;
    // σ of the robot's localisation, metres on x and y: the camera position the controller is
    // told differs from the true one by a new draw each frame.
    double localisation_noise = 0.003;
};

class Experiment {
public:
    explicit Experiment(const ExperimentConfig& config);  // throws saccade::Error for a bad config
    // One frame; false when the experiment is over (then frame() and record() are the last).
    bool step();
    const cv::Mat& frame() const { return frame_; }
    const FrameRecord& record() const { return record_; }
    const std::vector<std::string>& targets_reached() const { return reached_; }
    const AttentionController& controller() const { return controller_; }
    const RobotState& robot() const { return robot_; }  // after the last step
    double fps() const { return config_.fps; }
    const std::string& pipeline_notice() const { return pipeline_.notice(); }

private:
    void react(const Decision& decision, bool operation_done, const cv::Mat& saliency);
    void search(const Decision& decision);
    void turn_towards(const std::optional<cv::Rect>& foa);
    void approach(const Detection& detection);
    void look_beside(const cv::Rect& window, const cv::Mat& saliency);
    void occlude(const Detection& detection);
    void explore(const Decision& decision);
    // The world direction from the camera through an image point (not normalised).
    glm::dvec3 direction_of(cv::Point2d pixel) const;
    // A point in camera coordinates (a detection's position) in the world.
    glm::dvec3 in_world(const cv::Vec3d& camera_point) const;
    // Where the camera would look to centre an image point.
    std::pair<double, double> head_angles_towards(cv::Point2d pixel) const;
    void inspected_here(const cv::Rect& foa);
    cv::Mat inhibit_inspected(const cv::Mat& map) const;

    ExperimentConfig config_;
    SimulatedWorld world_;
    PinholeCamera camera_;
    Pipeline pipeline_;
    AttentionController controller_;
    RobotState robot_;
    std::mt19937 noise_random_;
    HeadControl head_;
    BaseControl base_;
    cv::Mat frame_;
    FrameRecord record_;
    long frame_index_ = 0;
    bool moved_ = false;             // the view moved during the last step
    // An operation: the approach to the target, then (where the task has a next target) a look
    // beside it, and done; none between operations.
    enum class Operation { none, approaching, looking, done };
    Operation operation_ = Operation::none;
    int looked_ = 0;  // frames of the look beside the target
    bool occlusion_scripted_ = false;
    int fruitless_ = 0;              // FOAs in a row without the target while searching
    double scan_side_ = 1.0;         // the side the head last turned to while searching: +1 left, −1 right
    int explored_ = 0;               // frames in BU_e after the task
    struct Inspected {
        glm::dvec3 direction;  // world, from the camera
        long frame;            // when
    };
    std::vector<Inspected> inspected_;  // directions looked at from here (3-D IOR)
    std::vector<std::string> reached_;
    glm::dvec3 last_estimate_{0.0};  // the current target's last estimated position, world
    struct Lost {
        glm::dvec3 where;  // world
        long frame;        // when
    };
    std::optional<Lost> lost_;  // the last target lost, until one is found
};

}  // namespace saccade
