// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The two scans of N(·) over a feature map (src/cpu/normalize.cpp), in the widest SIMD the CPU
// has (Highway's dynamic dispatch): the same result on each.
#include <cstddef>
#include <vector>

namespace saccade::cpu {

// min and max of `rows` × `cols` floats, rows `stride` floats apart.
void min_max(const float* map, std::size_t stride, int rows, int cols, float& lo, float& hi);

struct LocalMaxima {
    double sum = 0;     // of the scaled values, in the map's row-major order
    float largest = 0;  // the largest scaled value
    int count = 0;
};

// The local maxima of the (rows + 2) × (cols + 2) map `padded` (the map in a one-pixel frame of
// −∞, rows `stride` floats apart): the inside pixels at least as large as each of their 8
// neighbours whose scaled value (v − lo)·scale is at or above `threshold`. `scratch` holds a row
// of column maxima (it grows as needed).
LocalMaxima local_maxima(const float* padded, std::size_t stride, int rows, int cols, float lo, float scale, float threshold,
                         std::vector<float>& scratch);

}  // namespace saccade::cpu
