// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>

namespace saccade::cpu {

// One row of pass 1: `cols` BGR8 pixels → (I, RG, BY) floats, the hue zero where I is under
// `threshold`. In the widest SIMD the CPU has (Highway's dynamic dispatch: SSE4, AVX2, AVX-512):
// the same floats on each.
void channels_row(const std::uint8_t* bgr, float* irgby, int cols, float threshold);

}  // namespace saccade::cpu
