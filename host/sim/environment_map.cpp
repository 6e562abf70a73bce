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

// Cells of a side: about one region each, a side that is a whole number of them up to rounding
// counted as that number.
int cells_along(double side, double region) { return std::max(1, static_cast<int>(std::ceil(side / region - 1e-9))); }

}  // namespace

EnvironmentMap::EnvironmentMap(const PinholeCamera& camera, int size, double pan_limit, double tilt_limit)
    : camera_(camera), size_(size), pan_limit_(pan_limit), tilt_limit_(tilt_limit) {
    if (size < 1) throw Error("EnvironmentMap: size >= 1 expected, got " + std::to_string(size));
    if (!(pan_limit > 0 && pan_limit <= std::numbers::pi))
        throw Error("EnvironmentMap: a pan limit in (0, pi] radians expected, got " + std::to_string(pan_limit));
    if (!(tilt_limit > 0 && tilt_limit < std::numbers::pi / 2))
        throw Error("EnvironmentMap: a tilt limit in (0, pi/2) radians expected, got " + std::to_string(tilt_limit));
    pans_ = cells_along(2 * pan_limit, camera.size.width / camera.fx / size);
    tilts_ = cells_along(2 * tilt_limit, camera.size.height / camera.fy / size);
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

std::optional<cv::Point> EnvironmentMap::region_holding(int cell, const RobotState& robot) const {
    RobotState looking = robot;
    std::tie(looking.pan, looking.tilt) = head_angles_of(cell);
    const CameraPose pose = robot.camera();
    cv::Point2d pixel;
    if (!project(pose, camera_, pose.centre + looking.camera().forward, pixel)) return std::nullopt;
    const cv::Rect image({}, camera_.size);
    if (pixel.x < 0 || pixel.y < 0 || pixel.x >= image.width || pixel.y >= image.height) return std::nullopt;
    return cv::Point(cell_index(static_cast<int>(pixel.x), image.width, size_), cell_index(static_cast<int>(pixel.y), image.height, size_));
}

void EnvironmentMap::check(const FoveaMaps& maps) const {
    if (maps.empty() || maps.size != size_ || maps.windows.empty() || maps.windows[0] != cv::Rect({}, camera_.size))
        throw Error("EnvironmentMap: fovea maps of size " + std::to_string(size_) + " over the whole camera image expected");
}

void EnvironmentMap::observe(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot) {
    check(maps);
    for (int c = 0; c < cells(); ++c) {
        const std::optional<cv::Point> region = region_holding(c, robot);
        if (!region) continue;
        const auto at = [&](const cv::Mat& map) { return map.at<float>(*region); };  // level 0: the first size rows
        const float features = at(maps.S) - w.E * at(maps.E) - w.T * at(maps.T) - w.P * at(maps.P) - w.H * at(maps.H);
        salience_[static_cast<std::size_t>(c)] = features;
        most_salient_ = std::max(most_salient_.value_or(features), features);
    }
}

std::optional<EnvironmentLook> EnvironmentMap::better_out_of_view(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot,
                                                                  const VisitedDirections& visits) const {
    check(maps);
    if (!most_salient_) return std::nullopt;  // nothing observed to weigh the cells by
    double in_view = 0;
    cv::minMaxLoc(maps.S.rowRange(0, size_), nullptr, &in_view);
    const double radius = 0.5 * std::hypot(cell_pan_, cell_tilt_);  // half a cell's diagonal, as VisitedDirections' half a region's
    std::optional<EnvironmentLook> best;
    double best_turn = 0;
    for (int c = 0; c < cells(); ++c) {
        if (region_holding(c, robot)) continue;  // in view: its region competes in maps.S
        const auto [pan, tilt] = head_angles_of(c);
        // Visited as a region is in view: a visit nearer the cell's extent than half its diagonal.
        const auto near = [&, pan = pan, tilt = tilt](const glm::dvec3& visit) {
            const auto [visit_pan, visit_tilt] = head_angles_along(robot, visit);
            const double across = std::abs(std::remainder(visit_pan - pan, 2 * std::numbers::pi)) * std::cos(tilt);
            return std::hypot(std::max(across - 0.5 * cell_pan_ * std::cos(tilt), 0.0),
                              std::max(std::abs(visit_tilt - tilt) - 0.5 * cell_tilt_, 0.0)) < radius;
        };
        const auto [T, E] = visits.at(near);
        const float salience = salience_[static_cast<std::size_t>(c)];
        const bool unseen = std::isnan(salience);
        const float value = (unseen ? *most_salient_ : salience) + w.E * E + w.T * T;
        const double turn = std::max(std::abs(pan - robot.pan), std::abs(tilt - robot.tilt));  // pan and tilt turn at once
        if (!best || value > best->saliency || (value == best->saliency && turn < best_turn))
            best = EnvironmentLook{.pan = pan, .tilt = tilt, .unseen = unseen, .saliency = value}, best_turn = turn;
    }
    if (best && best->saliency > in_view) return best;  // a tie is not worth the turn
    return std::nullopt;
}

}  // namespace saccade
