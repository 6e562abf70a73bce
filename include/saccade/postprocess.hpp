// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What saliency benchmarks do to a map before they score it (docs/evaluation.md): bring it to the
// image's size, blur it, mix in a centre bias. `saccade saliency` writes maps with these steps and
// `saccade eval` applies them before scoring, so that a user can see what each adds. None is on
// unless asked for: a centre bias in particular raises AUC-Judd and NSS on any photograph and says
// nothing about the image (shuffled AUC discounts it).
#include <opencv2/core.hpp>

#include "saccade/export.hpp"
#include "saccade/maps.hpp"

namespace saccade SACCADE_EXPORT {

struct Postprocess {
    // σ of a Gaussian blur as a fraction of the map's width (the same fraction of the image's
    // width, at whatever size the map is): 0 leaves the map as it is.
    double blur = 0;
    // W of (1 − W)·map/max(map) + W·G, with G the centred Gaussian of center_bias_prior(): 0 leaves
    // the map as it is; 1 is the prior alone.
    double center_bias = 0;
};

// Throws saccade::Error unless 0 <= blur <= 1 and 0 <= center_bias <= 1 (and both finite).
void validate(const Postprocess& steps);

// The map's blur and centre bias, in that order, as CV_32F of the map's size. `map`: one channel,
// any depth. The map itself is not changed.
cv::Mat postprocess(const cv::Mat& map, const Postprocess& steps);

// G of the centre bias: exp(−(dx²/2σx² + dy²/2σy²)) from the centre of the frame, σ a quarter of
// each side (the fixations of free viewing cluster there), peak 1. CV_32F.
cv::Mat center_bias_prior(cv::Size size);

// One of the pipeline's maps (at maps.map_level) over the input frame, bilinearly: input pixel
// (x, y) takes the map's value at the point Maps::to_input puts there. CV_32F of maps.input_size.
cv::Mat to_input_size(const cv::Mat& map, const Maps& maps);

}  // namespace saccade
