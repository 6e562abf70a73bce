// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The second paper's control loop in the simulated world (Gonçalves, Sec. 4 and 6): the
// goncalves model's fovea, on a stereo head, chooses a region of interest; the head turns so that
// the region lands on the fovea centre (the image centre), stays still there for the difference
// fovea (M compares two frames of one view only), and the next region is chosen; the visited and
// interest maps T and E are kept in world directions, and the behaviour's profile sets the
// weights of S.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "saccade/attention/aruco_detector.hpp"
#include "saccade/attention/colour_model.hpp"
#include "saccade/attention/fovea_attention.hpp"
#include "saccade/fovea_pipeline.hpp"
#include "sim/environment_map.hpp"
#include "sim/motion.hpp"
#include "sim/robot.hpp"
#include "sim/visited_directions.hpp"
#include "sim/world.hpp"

namespace saccade {

struct FoveaDemoConfig {
    Profile behaviour = Profile::monitor;
    // The weights of S instead of the behaviour's profile (a learned policy's); none: the profile.
    // They are the high-level weights: a search still takes its low-level weights W.
    std::optional<TaskWeights> weights;
    unsigned seed = 1;        // the world's
    int max_frames = 300;
    double fps = 10;          // simulated frames per second
    double baseline = 0.12;   // metres from the left camera to the right one, along the left camera's x axis
    // Frames with the head still before a region is chosen: the first after a move has no
    // difference fovea (M = 0), the second has one.
    int still_frames = 2;
    // The fixations a visit is remembered for in T and E; 0: as many as there are regions of
    // level 0 (goncalves.size²), as FoveaAttention does.
    int visit_memory = 0;
    // search: the sign (its marker id) whose view from the start gives the target's model, its
    // colours (ColourModel): the likelihood that it appears in each region of a frame is the
    // low-level weights W of the features there (Sec. 6); the high-level weights stay the
    // search profile's. The search looks for a sign.
    int target_sign = 1;
    // search: false leaves W = 1, the search profile alone, to compare with. Either way the search
    // confirms or discards each region it visits by the marker at the fovea, and ends on the
    // target sign's.
    bool search_by_model = true;
    // reach: the sign (its marker id) that the arm reaches (Sec. 6: the search has found it, then
    // the arm reaches it): the head starts centred on it, and the haptic map H is 1 on the
    // regions of level 0 that its panel covers in view, where the hand touches it.
    int reached_sign = 1;
    // The person walks from where it starts straight at the robot and stops this far in front of
    // it (metres), instead of back and forth across the room: something that comes close, as
    // avoid's obstacle (Sec. 6); 0: it walks across the room.
    double person_stops_at = 0;
    double pan_limit = 1.6;   // radians either side of the base's heading
    double tilt_limit = 0.5;  // radians up and down
    Backend backend = Backend::cpu;
    PipelineOptions pipeline_options;
    GoncalvesConfig goncalves;
    MotionLimits limits;
};

// One frame of the loop.
struct FoveaDemoRecord {
    long frame = 0;
    double time = 0;                  // seconds
    Profile behaviour = Profile::monitor;
    double pan = 0, tilt = 0;         // the head's, radians, when the frame was taken
    bool head_still = true;           // the head did not move since the frame before
    cv::Point2f fovea_centre;         // input pixels
    TaskWeights weights;
    std::optional<FoveaFixation> fixation;  // the region chosen in this frame in view, if one was
    // Or the direction out of view that the attentional map of the environment chose instead: a
    // region seen before is visited as a fixation is; a direction never seen is only looked at.
    std::optional<EnvironmentLook> look;
    bool attended() const { return fixation || (look && !look->unseen); }
    std::string fixated;              // what the attended region's ray meets: "sign N", "spot", "person" or "room"
    glm::dvec3 fixated_direction{0};  // world, unit, from the camera
    bool found = false;               // search: the searched sign confirmed at the fovea in this frame
};

// Where a search confirmed its sign.
struct SearchFound {
    long frame = 0;
    int regions_attended = 0;  // until then, the confirmed one included
};

class FoveaDemo {
public:
    explicit FoveaDemo(const FoveaDemoConfig& config);  // throws saccade::Error for a bad config
    // One frame; false when the run is over (then frame() and record() are the last).
    bool step();
    const cv::Mat& frame() const { return frame_; }  // the left camera's
    const FoveaMaps& maps() const { return *maps_; }
    const FoveaDemoRecord& record() const { return record_; }
    // search: where the sign was confirmed; none yet (or another behaviour).
    const std::optional<SearchFound>& found() const { return found_; }
    const RobotState& robot() const { return robot_; }
    const SimulatedWorld& world() const { return world_; }
    const PinholeCamera& camera() const { return camera_; }
    double fps() const { return config_.fps; }
    const std::string& pipeline_notice() const { return pipeline_.notice(); }

private:
    void fixate(const FoveaMaps& maps, const Scene& scene, const CameraPose& pose);
    // The region chosen visited along `direction` (world, from the camera), named by what the
    // ray through `pixel` of `pose` meets; the head turns to centre it.
    void visit(const glm::dvec3& direction, const Scene& scene, const CameraPose& pose, cv::Point2d pixel);
    // The target sign's colour model, from a view of it from the start.
    void learn_search_model(const Sign& target);
    // Sec. 6's "confirm or else discard": confirms the search (found_) where the fovea's level-1
    // window around its centre, where the head brought the region just visited, shows the target
    // sign's marker on the sign the centre lies on; else discards the region.
    void confirm();
    const Sign& sign(int marker_id, const char* key) const;  // throws saccade::Error for none
    const Panel& panel_of(const Sign& sign, const Scene& scene) const;
    // H of the reached sign in the view from `pose`: 1 on the regions its panel's box overlaps.
    cv::Mat touched_regions(const Scene& scene, const CameraPose& pose) const;

    FoveaDemoConfig config_;
    SimulatedWorld world_;
    PinholeCamera camera_;
    FoveaPipeline pipeline_;
    VisitedDirections visits_;
    EnvironmentMap environment_;
    TaskWeights weights_;
    std::optional<ColourModel> searched_;  // search: the low-level weights W come from it
    std::optional<ArucoDetector> confirmer_;  // search: what confirms a visited region
    bool confirming_ = false;                 // a visited region waits for the head to be still there
    std::optional<SearchFound> found_;
    int attended_ = 0;                        // regions attended so far (FoveaDemoRecord::attended)
    RobotState robot_;
    HeadControl head_;
    cv::Mat frame_, right_;
    const FoveaMaps* maps_ = nullptr;
    FoveaDemoRecord record_;
    long frame_index_ = 0;
    bool head_moved_ = false;  // during the last step
    int still_ = 0;            // frames in a row with the head still
};

}  // namespace saccade
