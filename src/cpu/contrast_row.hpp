// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include "model/feature_maps.hpp"

namespace saccade::cpu {

// One row of a feature map from a centre–surround difference: plane `plane` of `cols` pixels of
// `channels` (1 or 3) floats each, through `contrast`. In the widest SIMD the CPU has (Highway's
// dynamic dispatch), the same floats on each.
void contrast_row(const float* difference, int channels, int plane, Contrast contrast, float* feature, int cols);

}  // namespace saccade::cpu
