// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What both backends of the goncalves model do on the host before the passes: check the
// caller's inputs, place the windows, and make the per-cell maps that are parameters of the
// saliency pass (P from the geometry; T, E, H, W from the caller's region maps).
#include "saccade/fovea.hpp"

namespace saccade {

// Throws saccade::Error naming the input: a region map of the wrong size or type, a value out of
// its range, a negative weight, a centre outside the frame.
void check_inputs(const FoveaInputs& inputs, int size);
// The right image of a stereo pair must be the frame's size and type (before either is
// converted to BGR8): throws saccade::Error naming it otherwise.
void check_right(const cv::Mat& right, const cv::Mat& frame);
cv::Point2f fovea_centre(const FoveaInputs& inputs, cv::Size input);
// Per cell of every level, the value of the region that holds the cell's centre (`fallback`
// everywhere when `regions` is empty).
void expand_regions(const cv::Mat& regions, float fallback, const std::vector<cv::Rect>& windows, int size, cv::Mat& cells);
// P = 1 − |cell centre − fovea centre| / the largest such distance in the image.
void proximity(const std::vector<cv::Rect>& windows, int size, cv::Point2f centre, cv::Mat& P);
// All of the above into maps: size, centre, windows, P, T, E, H, W.
void prepare_fovea(const FoveaInputs& inputs, const GoncalvesConfig& config, cv::Size input, FoveaMaps& maps);

}  // namespace saccade
