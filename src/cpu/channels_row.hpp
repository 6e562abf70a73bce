// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>

namespace saccade::cpu {

// The rows of pass 1, in the widest SIMD the CPU has (Highway's dynamic dispatch: SSSE3, SSE4,
// AVX2, AVX-512, or its scalar target), the same results on each.

// `cols` BGR8 pixels → (I, RG, BY) floats, the hue zero where I is under `threshold`.
void channels_row(const std::uint8_t* bgr, float* irgby, int cols, float threshold);

// The largest b + g + r of `cols` BGR8 pixels.
int max_sum_of_row(const std::uint8_t* bgr, int cols);

}  // namespace saccade::cpu
