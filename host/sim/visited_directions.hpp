// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gonçalves' visited map T and interest map E (Sec. 6: a region is "turned off" by resetting T
// and E after each attentional visit) kept over directions in the world instead of the image's
// regions, so that a region seen again from another head pose still counts as visited.
#include <functional>
#include <utility>
#include <vector>

#include <glm/vec3.hpp>
#include <opencv2/core.hpp>

#include "saccade/attention/pinhole_camera.hpp"
#include "sim/robot.hpp"

namespace saccade {

// Which of the visit maps the visits reset; the others stay 1 everywhere.
struct VisitMaps {
    bool T = true, E = true;
};

class VisitedDirections {
public:
    // `size`: the regions of level 0 per side (goncalves.size); `memory`: the fixations a visit is
    // remembered for (≥ 1); `resets`: the maps the visits turn off.
    VisitedDirections(int size, int memory, VisitMaps resets = {});

    // A fixation along `direction` (world, from the camera centre; any length).
    void visit(const glm::dvec3& direction);
    long fixations() const { return fixations_; }

    // T and E over the size × size regions of level 0 (the whole image) as the camera at `pose`
    // sees them: a region that comes nearer than half a region's diagonal to where a visit of
    // the last `memory` fixations falls in the image is visited, T = 0, and its E = (fixations
    // since the latest such visit) / memory; elsewhere T = E = 1, and a map not in `resets` is 1
    // everywhere. So every cell of a region not visited lies at least that far from every visit.
    std::pair<cv::Mat, cv::Mat> maps(const CameraPose& pose, const PinholeCamera& camera) const;
    // T and E of a place outside the image by the same rule, where `near` says which visits of the
    // memory (their unit directions) fall near it.
    std::pair<float, float> at(const std::function<bool(const glm::dvec3&)>& near) const;

private:
    // T and E of a region whose latest visit was fixation `latest` (0: none in the memory).
    std::pair<float, float> maps_of(long latest) const;

    int size_, memory_;
    VisitMaps resets_;
    struct Visit {
        glm::dvec3 direction;  // unit
        long fixation;         // its number, from 1
    };
    std::vector<Visit> visits_;
    long fixations_ = 0;
};

}  // namespace saccade
