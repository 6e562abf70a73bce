// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/maps.hpp"

#include <cmath>

namespace saccade {

std::string to_string(Feature feature) {
    switch (feature) {
        case Feature::intensity: return "intensity";
        case Feature::color: return "color";
        case Feature::orientation: return "orientation";
    }
    return "unknown";
}

// pyr_down keeps the even samples: pixel i of level l sits at pixel i·2^l of the frame.
cv::Point2f Maps::to_input(cv::Point map_pixel) const {
    const float scale = std::ldexp(1.0f, map_level);
    return {map_pixel.x * scale, map_pixel.y * scale};
}

cv::Point2f Maps::to_map(cv::Point2f input_point) const {
    const float scale = std::ldexp(1.0f, -map_level);
    return {input_point.x * scale, input_point.y * scale};
}

}  // namespace saccade
