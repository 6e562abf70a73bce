// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <vector>

#include <opencv2/core.hpp>

#include "model/gabor_kernels.hpp"

namespace saccade::cpu {

// The even and odd Gabor responses of a CV_32F intensity plane by the separable form of the
// kernels (`s`, `envelope`, of radius R), correlation with reflect-101 borders, as cv::filter2D
// with the 2-D kernels does; in the widest SIMD the CPU has (Highway's dynamic dispatch), the
// same floats on each. `storage` holds the row-filtered planes (it grows as needed). False, and
// nothing made, for a radius other than 1 … 7.
bool gabor_separable(const cv::Mat& intensity, const model::GaborKernels::Separable& s, const std::vector<float>& envelope,
                     int radius, cv::Mat& even, cv::Mat& odd, std::vector<float>& storage);

}  // namespace saccade::cpu
