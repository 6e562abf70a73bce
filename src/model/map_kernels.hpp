// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The 1-D Gaussians that filter the maps (the iterative N(·) and the saliency blur), as taps
// 0 … reach of a symmetric kernel; both backends filter with the same taps.
#include <vector>

#include <opencv2/core.hpp>

namespace saccade::model {

// The taps 0 … ⌈3σ⌉ of the saliency blur, σ = blur × the map's width, normalised to sum 1 over
// −⌈3σ⌉ … ⌈3σ⌉ (empty for σ = 0).
std::vector<float> saliency_blur_kernel(cv::Size map_size, float blur);
// A Gaussian's taps 0 … reach, normalised to sum 1 over −reach … reach.
std::vector<float> gaussian_taps(double sigma, int reach);
// The iterative method's kernels: a 1-D Gaussian of σ = fraction × the longer side, normalised to
// sum 1 over ±min(⌈3σ⌉, ⌊shorter side/2⌋ − 1) (the iLab toolkit's reach), the taps for 0 … reach.
std::vector<float> iterative_kernel(cv::Size size, float fraction);

}  // namespace saccade::model
