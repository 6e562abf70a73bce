// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Gabor pairs of the orientation channel (pass 3), made once per configuration: the CPU
// reference filters with them and the Vulkan backend uploads their taps.
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade::model {

struct GaborKernels {
    std::vector<cv::Mat> even, odd;  // one CV_32F kernel pair per orientation
    // The same pairs in separable form, which gabor() filters with (equal up to float rounding):
    // even + i·odd = [v(y)·u(x) − c_θ·g(y)·g(x)] / Σ envelope, with g the 1-D Gaussian,
    // u(x) = g(x)·exp(i·k·cos θ·x), v(y) = g(y)·exp(i·k·sin θ·y) and c_θ the DC correction.
    // Taps for the offsets 0 … size/2: the cosine parts and g are even in the offset, the sine
    // parts odd. The column taps carry the 1 / Σ envelope.
    struct Separable {
        std::vector<float> row_cos, row_sin, col_cos, col_sin, col_dc;
    };
    std::vector<Separable> separable;  // one per orientation
    std::vector<float> envelope;       // g: the row taps of the DC term
};
GaborKernels make_gabor_kernels(const GaborConfig& config);

}  // namespace saccade::model
