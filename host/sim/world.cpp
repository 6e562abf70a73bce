// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/world.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <numbers>
#include <random>

#include "sim/props.hpp"

namespace saccade {

namespace {

constexpr double person_width = 0.6, person_height = 1.7;
constexpr double walk_x = 7.5, walk_half_span = 3.5;  // the person walks along Y at X = 7.5 m

}  // namespace

SimulatedWorld::SimulatedWorld(const WorldConfig& config) : config_(config) {
    // Each sign faces the robot's start (1, 0): at a different distance and bearing. The second
    // stands to the first one's left, in view beside it from where the robot stops in front of the
    // first, as the paper's second sign was when its robot turned its head there (its frame 45).
    const glm::dvec3 start(1.0, 0.0, 0.0);
    const std::vector<glm::dvec3> places{{5.0, 2.2, 1.3}, {5.5, 4.2, 1.3}, {10.5, 1.5, 1.3}};
    for (std::size_t i = 0; i < places.size(); ++i) {
        const glm::dvec3& p = places[i];
        const Sign sign{static_cast<int>(i + 1), p, std::atan2(start.y - p.y, start.x - p.x)};
        signs_.push_back(sign);
        scene_.panels.push_back(upright_panel(sign.centre, sign.yaw, config.sign_side, config.sign_side,
                                              sign_texture(sign.marker_id, config.dictionary, config.marker_fraction)));
    }
    std::mt19937 random(config.seed);
    std::uniform_real_distribution<double> along(-4.0, 4.0), height(1.6, 2.6);
    for (int i = 0; i < 3; ++i)
        scene_.panels.push_back(upright_panel({scene_.room.length - 0.01, along(random), height(random)}, std::numbers::pi,
                                              0.25, 0.25, spot_texture()));
    person_panel_ = scene_.panels.size();
    scene_.panels.push_back(upright_panel(person_position(0), std::numbers::pi, person_width, person_height, person_texture()));
}

void SimulatedWorld::walk_person(const glm::dvec3& from, const glm::dvec3& via, const glm::dvec3& to, double start_time,
                                 double pause) {
    const auto on_floor = [](const glm::dvec3& p) { return glm::dvec3(p.x, p.y, person_height / 2); };
    walk_ = Walk{on_floor(from), on_floor(via), on_floor(to), start_time, pause};
}

glm::dvec3 SimulatedWorld::person_position(double time) const {
    if (walk_) {
        // Where a walk from a to b is after `walked` metres of it, and how far it is.
        const auto along = [](const glm::dvec3& a, const glm::dvec3& b, double walked) {
            const double length = glm::length(b - a);
            return length > 0 ? a + std::clamp(walked / length, 0.0, 1.0) * (b - a) : b;
        };
        const double walked = std::max(0.0, time - walk_->start_time) * config_.person_speed;
        const double first = glm::length(walk_->via - walk_->from);
        if (walked <= first) return along(walk_->from, walk_->via, walked);
        const double after_pause = walked - first - walk_->pause * config_.person_speed;
        return after_pause <= 0 ? walk_->via : along(walk_->via, walk_->to, after_pause);
    }
    // Back and forth across the room: a triangle wave in Y.
    const double period = 4 * walk_half_span / config_.person_speed;
    const double phase = std::fmod(time, period) / period;
    const double y = walk_half_span * (phase < 0.5 ? 4 * phase - 1 : 3 - 4 * phase);
    return {walk_x, y, person_height / 2};
}

std::string SimulatedWorld::panel_name(std::size_t panel) const {
    if (panel < signs_.size()) return "sign " + std::to_string(signs_[panel].marker_id);  // the signs come first
    return panel == person_panel_ ? "person" : "spot";
}

const Scene& SimulatedWorld::scene_at(double time) {
    scene_.panels[person_panel_] =
        upright_panel(person_position(time), std::numbers::pi, person_width, person_height, scene_.panels[person_panel_].texture);
    return scene_;
}

}  // namespace saccade
