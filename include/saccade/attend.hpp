// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "saccade/export.hpp"
#include "saccade/maps.hpp"

namespace saccade SACCADE_EXPORT {

struct Fixation {
    cv::Point2f position;  // input pixel coordinates
    float value = 0;       // the map's value there
};

// Winner-take-all with inhibition of return: the `count` most salient locations of `map` (CV_32F,
// any size; its pixel x lies at x · input width / map width) in the order they are attended.
// After each winner a disk of radius config.ior_radius · min(input_size) around it is
// suppressed. Stops early when the rest of the map is zero or inhibited.
std::vector<Fixation> attend(const cv::Mat& map, cv::Size input_size, int count,
                             const FixationsConfig& config = {});
// The same on one of the pipeline's maps (maps.saliency, maps.surprise): its pixels lie where
// Maps::to_input puts them (the last column and row of a frame whose side is not a multiple of
// 2^map_level stand for fewer input pixels than the others).
std::vector<Fixation> attend(const Maps& maps, const cv::Mat& map, int count, const FixationsConfig& config = {});

}  // namespace saccade
