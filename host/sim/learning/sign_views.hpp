// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The learning environment of the weight policy: views of the simulated world in which the task
// is to attend a sign (the task-relevant regions), among the bright spots, the blue wall and the
// walking person. Each view is a random robot pose facing roughly towards one sign, at a random
// time, with the frame 0.2 s before it, so that the person's walk is motion.
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/attention/pinhole_camera.hpp"
#include "sim/world.hpp"

namespace saccade {

struct SignView {
    cv::Mat previous;                // BGR8, 0.2 s before `frame`: the person walked on
    cv::Mat frame;                   // BGR8
    std::vector<cv::Rect> signs;     // the visible signs' boxes, input pixels
};

// The camera the learning renders its views with: 320 × 240 with the default camera's 62° field,
// four times as fast to render as 640 × 480.
inline PinholeCamera learning_camera() { return {.fx = 262.5, .fy = 262.5, .cx = 159.5, .cy = 119.5, .size = {320, 240}}; }

class SignViews {
public:
    // Views of a SimulatedWorld of `seed`, rendered through `camera`.
    SignViews(unsigned seed, const PinholeCamera& camera);
    // View `index`: the same index, the same view; at least one sign is in it.
    SignView view(unsigned index);

private:
    unsigned seed_;
    PinholeCamera camera_;
    WorldConfig config_;
    SimulatedWorld world_;
};

}  // namespace saccade
