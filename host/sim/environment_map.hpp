// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gonçalves' attentional map of the environment (Sec. 6, monitoring: "the system keeps an
// attentional map of the environment compatible with the current perception" and "keeps
// visiting all regions of the environment"): the salience each direction within the head's reach
// had when it was last in view, so that a region out of view competes with the ones in view.
// A direction never seen counts as salient as the most salient one seen, so that the head looks
// at every part of its reach before it settles on the parts it has seen.
#include <optional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>

#include "saccade/attention/pinhole_camera.hpp"
#include "saccade/config.hpp"
#include "saccade/fovea.hpp"
#include "sim/robot.hpp"
#include "sim/visited_directions.hpp"

namespace saccade {

// Where the head should turn instead of fixating in view.
struct EnvironmentLook {
    double pan = 0, tilt = 0;  // the head's, to centre the direction
    bool unseen = false;       // never in view so far
    float saliency = 0;        // what it competed with: feature salience + w_E·E + w_T·T
};

class EnvironmentMap {
public:
    // The directions the head can centre, pan ±pan_limit (0 < pan_limit ≤ π) and tilt ±tilt_limit
    // (0 < tilt_limit < π/2) about the base, in cells of about one level-0 region of `camera`'s
    // image centre (`size` regions per side). Throws saccade::Error for limits or a size out of range.
    EnvironmentMap(const PinholeCamera& camera, int size, double pan_limit, double tilt_limit);

    // Each cell in view takes the feature salience of the level-0 region that holds its centre:
    // S less its w_E·E + w_T·T + w_P·P + w_H·H (those of the visits and the fovea, not of the
    // scene), which leaves the features' terms times the region's low-level weight W.
    void observe(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot);
    // The cell out of view (of `robot`'s camera) that beats the best level-0 region in view
    // (maps.S), with E and T of the cell's direction from `visits` (P = H = 0 there), if one does;
    // of the cells that tie, the one the head reaches soonest.
    std::optional<EnvironmentLook> better_out_of_view(const FoveaMaps& maps, const TaskWeights& w, const RobotState& robot,
                                                      const VisitedDirections& visits) const;
    int cells() const { return pans_ * tilts_; }
    int seen() const;

private:
    std::pair<double, double> head_angles_of(int cell) const;  // (pan, tilt) centring the cell
    // The level-0 region whose pixels hold the cell's centre in `robot`'s view; none out of view.
    std::optional<cv::Point> region_holding(int cell, const RobotState& robot) const;
    void check(const FoveaMaps& maps) const;

    PinholeCamera camera_;
    int size_;
    double pan_limit_, tilt_limit_, cell_pan_, cell_tilt_;
    int pans_, tilts_;
    std::vector<float> salience_;  // per cell, pan-major rows of tilt; NaN: never seen
    std::optional<float> most_salient_;  // of every observation so far
};

}  // namespace saccade
