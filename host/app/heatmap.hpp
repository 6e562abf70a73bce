// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/attend.hpp"

namespace saccade::cli {

// An image as the pipeline accepts it (8- or 16-bit grey, BGR or BGRA) as 8-bit BGR.
cv::Mat to_bgr8(const cv::Mat& image);

// The saliency map over the image it comes from, for people to look at: upsampled to the image,
// colour-mapped (JET, scaled to its own peak) and blended half and half with the image, with the
// fixations drawn as circles numbered in the order they are attended. Returns 8-bit BGR.
// image: 8- or 16-bit grey, BGR or BGRA, as the pipeline accepts it.
cv::Mat render_heatmap(const cv::Mat& image, const cv::Mat& saliency, const std::vector<Fixation>& fixations);

}  // namespace saccade::cli
