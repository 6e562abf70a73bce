// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `saccade saliency` writes for the goncalves model: its fovea maps as pictures over the
// image and its fixations (the regions of interest) as the program's JSON.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "saccade/attention/fovea_attention.hpp"
#include "saccade/attend.hpp"
#include "saccade/fovea.hpp"

namespace saccade::cli {

// A fovea stack (one of maps' CV_32F (levels·size) × size maps) as an image of the input's size:
// every cell's value over the pixels it covers, level 0 first, so that each finer level lies over
// the coarser ones around the fovea centre.
cv::Mat fovea_picture(const FoveaMaps& maps, const cv::Mat& stack);

// As the heat map marks them: position and S.
std::vector<Fixation> as_fixations(const std::vector<FoveaFixation>& fixations);

// {x, y, value (S), level} per fixation, in input pixels.
nlohmann::ordered_json describe_fixations(const std::vector<FoveaFixation>& fixations);

}  // namespace saccade::cli
