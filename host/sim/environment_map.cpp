// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/environment_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>

#include "saccade/error.hpp"
#include "sim/scene.hpp"

namespace saccade {

namespace {

constexpr float never_seen = std::numeric_limits<float>::quiet_NaN();

}  // namespace

EnvironmentMap::EnvironmentMap(const PinholeCamera& camera, int size, double pan_limit, double tilt_limit)
    : camera_(camera), size_(size), pan_limit_(pan_limit), tilt_limit_(tilt_limit) {
    if (size < 1) throw Error("EnvironmentMap: size >= 1 expected, got " + std::to_string(size));
    if (!(pan_limit >= 0) || !(tilt_limit >= 0)) throw Error("EnvironmentMap: pan and tilt limits >= 0 expected");
    pans_ = std::max(1, static_cast<int>(std::ceil(2 * pan_limit / (camera.size.width / camera.fx / size))));
    tilts_ = std::max(1, static_cast<int>(std::ceil(2 * tilt_limit / (camera.size.height / camera.fy / size))));
    cell_pan_ = 2 * pan_limit / pans_;
    cell_tilt_ = 2 * tilt_limit / tilts_;
    salience_.assign(static_cast<std::size_t>(cells()), never_seen);
}

int EnvironmentMap::seen() const {
    return static_cast<int>(std::ranges::count_if(salience_, [](float s) { return !std::isnan(s); }));
}

std::pair<double, double> EnvironmentMap::head_angles_of(int cell) const {
    return {-pan_limit_ + (cell / tilts_ + 0.5) * cell_pan_, -tilt_limit_ + (cell % tilts_ + 0.5) * cell_tilt_};
}

void EnvironmentMap::observe(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot) {
    const CameraPose pose = robot.camera();
    const cv::Rect whole = maps.windows.at(0);
    std::vector<float> fresh(salience_.size(), never_seen);
    for (int y = 0; y < size_; ++y)
        for (int x = 0; x < size_; ++x) {
            const cv::Point2d centre(whole.x + (x + 0.5) * whole.width / size_, whole.y + (y + 0.5) * whole.height / size_);
            auto [pan, tilt] = head_angles_along(robot, direction_through(pose, camera_, centre));
            pan = std::remainder(pan, 2 * std::numbers::pi);
            const int p = static_cast<int>(std::floor((pan + pan_limit_) / cell_pan_));
            const int t = static_cast<int>(std::floor((tilt + tilt_limit_) / cell_tilt_));
            if (p < 0 || p >= pans_ || t < 0 || t >= tilts_) continue;  // out of the head's reach
            const float features = maps.S.at<float>(y, x) - w.E * maps.E.at<float>(y, x) - w.T * maps.T.at<float>(y, x) -
                                   w.P * maps.P.at<float>(y, x) - w.H * maps.H.at<float>(y, x);
            float& cell = fresh[static_cast<std::size_t>(p * tilts_ + t)];
            cell = std::isnan(cell) ? features : std::max(cell, features);
            most_salient_ = std::max(most_salient_, features);
        }
    for (std::size_t c = 0; c < fresh.size(); ++c)
        if (!std::isnan(fresh[c])) salience_[c] = fresh[c];
}

std::optional<EnvironmentLook> EnvironmentMap::better_out_of_view(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot,
                                                                  const VisitedDirections& visits) const {
    double in_view = 0;
    cv::minMaxLoc(maps.S.rowRange(0, size_), nullptr, &in_view);
    const CameraPose pose = robot.camera();
    const double radius = 0.5 * std::hypot(cell_pan_, cell_tilt_);  // as VisitedDirections' half a region's diagonal
    std::optional<EnvironmentLook> best;
    double best_turn = 0;
    for (int c = 0; c < cells(); ++c) {
        RobotState looking = robot;
        std::tie(looking.pan, looking.tilt) = head_angles_of(c);
        const glm::dvec3 d = looking.camera().forward;
        cv::Point2d pixel;
        if (project(pose, camera_, pose.centre + d, pixel) && pixel.x >= 0 && pixel.y >= 0 && pixel.x < camera_.size.width &&
            pixel.y < camera_.size.height)
            continue;  // in view: its region competes in maps.S
        const bool unseen = std::isnan(salience_[static_cast<std::size_t>(c)]);
        const auto [T, E] = visits.at(d, radius);
        const float value = (unseen ? most_salient_ : salience_[static_cast<std::size_t>(c)]) + w.E * E + w.T * T;
        const double turn = std::max(std::abs(looking.pan - robot.pan), std::abs(looking.tilt - robot.tilt));  // pan and tilt turn at once
        if (!best || value > best->saliency || (value == best->saliency && turn < best_turn))
            best = EnvironmentLook{.pan = looking.pan, .tilt = looking.tilt, .unseen = unseen, .saliency = value}, best_turn = turn;
    }
    if (best && best->saliency > in_view) return best;
    return std::nullopt;
}

}  // namespace saccade
