// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/fovea_demo.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"

namespace saccade {

namespace {

FoveaDemoConfig checked(FoveaDemoConfig config) {
    if (config.max_frames < 1) throw Error("the fovea demo needs max_frames >= 1");
    if (!(config.fps > 0)) throw Error("the fovea demo needs fps > 0");
    if (!(config.baseline > 0)) throw Error("the fovea demo needs a stereo baseline > 0 metres");
    if (config.still_frames < 1) throw Error("the fovea demo needs still_frames >= 1");
    if (config.visit_memory < 0) throw Error("the fovea demo needs visit_memory >= 0 fixations (0: size²)");
    if (config.visit_memory == 0) config.visit_memory = config.goncalves.size * config.goncalves.size;
    if (!(config.person_stops_at >= 0)) throw Error("the fovea demo needs person_stops_at >= 0 metres (0: the person walks across the room)");
    if (!(config.pan_limit > 0 && config.pan_limit <= std::numbers::pi)) throw Error("the fovea demo needs a pan_limit in (0, pi] radians");
    if (!(config.tilt_limit > 0 && config.tilt_limit < std::numbers::pi / 2)) throw Error("the fovea demo needs a tilt_limit in (0, pi/2) radians");
    return config;
}

// The bounding box in the image of a panel's corners in front of the camera; empty for none. (A
// panel across the camera's plane would get the box of its corners in front only: none stands so
// near in this world.)
cv::Rect panel_box(const Panel& panel, const CameraPose& pose, const PinholeCamera& camera) {
    std::vector<cv::Point2f> corners;
    for (const glm::dvec3& corner : {panel.origin, panel.origin + panel.u, panel.origin + panel.v, panel.origin + panel.u + panel.v}) {
        cv::Point2d pixel;
        if (project(pose, camera, corner, pixel)) corners.emplace_back(pixel);
    }
    return corners.empty() ? cv::Rect() : cv::boundingRect(corners);
}

// Which of the paper's mechanisms a behaviour uses (Sec. 6 and Fig. 5): monitor keeps the
// attentional map of the environment, and search visits "the most probable positions in the
// attentional maps"; monitor's T and E are "var", reset by each visit, and search's T discards a
// candidate once seen (its w_E is 0); reach and avoid attend to the view and keep T = E = 1.
bool keeps_environment_map(Profile behaviour) { return behaviour == Profile::monitor || behaviour == Profile::search; }
VisitMaps visits_reset(Profile behaviour) {
    return {.T = behaviour == Profile::monitor || behaviour == Profile::search, .E = behaviour == Profile::monitor};
}

Config goncalves_config(const GoncalvesConfig& goncalves) {
    Config config;
    config.model = Model::goncalves;
    config.goncalves = goncalves;
    return config;
}

}  // namespace

FoveaDemo::FoveaDemo(const FoveaDemoConfig& config)
    : config_(checked(config)),
      world_(WorldConfig{.seed = config.seed}),
      pipeline_(goncalves_config(config_.goncalves), config_.backend, config_.pipeline_options),
      visits_(config_.goncalves.size, config_.visit_memory, visits_reset(config_.behaviour)),
      environment_(camera_, config_.goncalves.size, config_.pan_limit, config_.tilt_limit),
      weights_(config_.weights.value_or(config_.goncalves.profiles[config_.behaviour])) {
    if (config_.behaviour == Profile::search) {
        const Sign& target = sign(config_.target_sign, "target_sign");
        if (config_.search_by_model) learn_search_model(target);
        confirmer_.emplace(ArucoDetectorConfig{.dictionary = world_.dictionary()});
    }
    if (config_.behaviour == Profile::reach) {
        const Sign& reached = sign(config_.reached_sign, "reached_sign");
        const auto [pan, tilt] = head_angles_along(robot_, reached.centre - robot_.camera().centre);
        if (std::abs(std::remainder(pan, 2 * std::numbers::pi)) > config_.pan_limit || std::abs(tilt) > config_.tilt_limit)
            throw Error("the fovea demo's reached_sign " + std::to_string(config_.reached_sign) + " is beyond the head's pan or tilt limit");
        robot_.pan = std::remainder(pan, 2 * std::numbers::pi), robot_.tilt = tilt;
    }
    if (config_.person_stops_at > 0) {  // in front of the base, whichever way the head looks
        const glm::dvec3 ahead(std::cos(robot_.heading), std::sin(robot_.heading), 0);
        const glm::dvec3 in_front = robot_.camera().centre + config_.person_stops_at * ahead;
        world_.walk_person(world_.person_position(0), in_front, in_front, 0, 0);
    }
}

const Sign& FoveaDemo::sign(int marker_id, const char* key) const {
    const auto& signs = world_.signs();
    const auto found = std::ranges::find(signs, marker_id, &Sign::marker_id);
    if (found == signs.end()) throw Error(std::string("the fovea demo's ") + key + " " + std::to_string(marker_id) + " is not a sign of the world");
    return *found;
}

const Panel& FoveaDemo::panel_of(const Sign& sign, const Scene& scene) const {
    return scene.panels[static_cast<std::size_t>(&sign - world_.signs().data())];  // the signs' panels come first
}

void FoveaDemo::learn_search_model(const Sign& target) {
    RobotState looking = robot_;
    std::tie(looking.pan, looking.tilt) = head_angles_along(looking, target.centre - looking.camera().centre);
    const CameraPose pose = looking.camera();
    const Scene& scene = world_.scene_at(0);
    const Panel& panel = panel_of(target, scene);
    cv::Mat view;
    render(scene, pose, camera_, view);
    searched_.emplace(view, panel_box(panel, pose, camera_));
}

cv::Mat FoveaDemo::touched_regions(const Scene& scene, const CameraPose& pose) const {
    const Sign& reached = sign(config_.reached_sign, "reached_sign");
    const Panel& panel = panel_of(reached, scene);
    const int size = config_.goncalves.size;
    const cv::Rect box = panel_box(panel, pose, camera_);
    cv::Mat H(size, size, CV_32F, cv::Scalar(0));
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if ((cell_rect(cv::Rect({}, camera_.size), size, {x, y}) & box).area() > 0) H.at<float>(y, x) = 1;
    return H;
}

bool FoveaDemo::step() {
    if (frame_index_ >= config_.max_frames) return false;
    const double time = frame_index_ / config_.fps;
    const Scene& scene = world_.scene_at(time);
    const CameraPose left = robot_.camera();
    CameraPose right = left;
    right.centre += config_.baseline * left.right;
    render(scene, left, camera_, frame_);
    render(scene, right, camera_, right_);
    if (head_moved_) pipeline_.reset();  // the difference fovea would compare two views
    still_ = head_moved_ ? 1 : still_ + 1;

    FoveaInputs inputs;
    inputs.centre = cv::Point2f(static_cast<float>(camera_.cx), static_cast<float>(camera_.cy));
    std::tie(inputs.T, inputs.E) = visits_.maps(left, camera_);
    inputs.weights = weights_;
    inputs.right = right_;
    if (config_.behaviour == Profile::reach) inputs.H = touched_regions(scene, left);
    if (searched_) inputs.W = searched_->likelihood(frame_, config_.goncalves.size);
    maps_ = &pipeline_.process(frame_, inputs);
    if (keeps_environment_map(config_.behaviour)) environment_.observe(*maps_, weights_, robot_);

    record_ = {.frame = frame_index_,
               .time = time,
               .behaviour = config_.behaviour,
               .pan = robot_.pan,
               .tilt = robot_.tilt,
               .head_still = !head_moved_,
               .fovea_centre = maps_->centre,
               .weights = weights_};
    if (confirming_ && !head_moved_) confirm();
    if (still_ >= config_.still_frames && !found_) fixate(*maps_, scene, left);  // a search ends where it confirms
    attended_ += record_.attended();
    head_moved_ = head_.step(robot_, 1.0 / config_.fps, config_.limits);
    ++frame_index_;
    return true;
}

// The region of interest in view, or the environment map's out of view where that beats it.
void FoveaDemo::fixate(const FoveaMaps& maps, const Scene& scene, const CameraPose& pose) {
    still_ = 0;
    confirming_ = false;  // a region not yet confirmed gives way to the new choice
    const std::optional<EnvironmentLook> look =
        keeps_environment_map(config_.behaviour) ? environment_.better_out_of_view(maps, weights_, robot_, visits_) : std::nullopt;
    if (look) {
        record_.look = look;
        RobotState looking = robot_;
        looking.pan = look->pan, looking.tilt = look->tilt;
        if (look->unseen)
            head_.look_at(look->pan, look->tilt);
        else
            visit(looking.camera().forward, scene, looking.camera(), {camera_.cx, camera_.cy});
        return;
    }
    const FoveaFixation fixation = region_of_interest(maps);
    record_.fixation = fixation;
    visit(direction_through(pose, camera_, fixation.position), scene, pose, fixation.position);
}

void FoveaDemo::confirm() {
    confirming_ = false;
    const std::vector<cv::Rect>& windows = maps_->windows;
    const cv::Rect& fovea = windows[std::min<std::size_t>(1, windows.size() - 1)];
    const cv::Point centre(cvRound(maps_->centre.x), cvRound(maps_->centre.y));
    // On the sign: the fovea centre lies within the marker's box grown by its own size on every
    // side, about the sign's panel (the marker is 0.4 of the sign's side).
    const auto on_the_sign = [&](const Detection& d) {
        const cv::Rect& m = d.box;
        return d.identity == config_.target_sign && cv::Rect(m.x - m.width, m.y - m.height, 3 * m.width, 3 * m.height).contains(centre);
    };
    if (std::ranges::none_of(confirmer_->detect(frame_, fovea), on_the_sign)) return;  // discard
    found_ = SearchFound{.frame = frame_index_, .regions_attended = attended_};
    record_.found = true;
}

void FoveaDemo::visit(const glm::dvec3& direction, const Scene& scene, const CameraPose& pose, cv::Point2d pixel) {
    visits_.visit(direction);
    confirming_ = confirmer_.has_value();
    const std::optional<std::size_t> panel = panel_at(scene, pose, camera_, pixel);
    record_.fixated = panel ? world_.panel_name(*panel) : "room";
    record_.fixated_direction = glm::normalize(direction);
    const auto [pan, tilt] = head_angles_along(robot_, direction);
    head_.look_at(std::clamp(std::remainder(pan, 2 * std::numbers::pi), -config_.pan_limit, config_.pan_limit),
                  std::clamp(tilt, -config_.tilt_limit, config_.tilt_limit));
}

}  // namespace saccade
