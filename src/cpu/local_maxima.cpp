// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Compiled once per SIMD target by Highway's foreach_target.h (the file includes itself), with
// -ffp-contract=off (src/CMakeLists.txt), so that every target rounds as the others do.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/local_maxima.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include <hwy/highway.h>

#include "cpu/local_maxima.hpp"

HWY_BEFORE_NAMESPACE();
namespace saccade::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

void MinMax(const float* HWY_RESTRICT map, std::size_t stride, int rows, int cols, float& lo, float& hi) {
    const hn::ScalableTag<float> d;
    const int lanes = static_cast<int>(hn::Lanes(d));
    auto vlo = hn::Set(d, std::numeric_limits<float>::infinity()), vhi = hn::Neg(vlo);
    lo = std::numeric_limits<float>::infinity();
    hi = -lo;
    for (int y = 0; y < rows; ++y) {
        const float* row = map + y * stride;
        int x = 0;
        for (; x + lanes <= cols; x += lanes) {
            const auto v = hn::LoadU(d, row + x);
            vlo = hn::Min(vlo, v);
            vhi = hn::Max(vhi, v);
        }
        for (; x < cols; ++x) {
            lo = std::min(lo, row[x]);
            hi = std::max(hi, row[x]);
        }
    }
    lo = std::min(lo, hn::GetLane(hn::MinOfLanes(d, vlo)));
    hi = std::max(hi, hn::GetLane(hn::MaxOfLanes(d, vhi)));
}

// The pixels x … x + Lanes(d) − 1 of a row that pass (scaled value at or above the threshold,
// and v at or above the largest of its 3 × 3 neighbourhood: the same as not below any of the 8
// neighbours, the maps holding no NaN), as bits, pixel x lowest. `column_max` holds the largest
// of each padded column's three rows around the row.
template <class D>
HWY_INLINE std::uint64_t passing(D d, const float* row, const float* column_max, int x, float lo, float scale, float threshold) {
    const auto v = hn::LoadU(d, row + x);
    const auto largest_around =
        hn::Max(hn::Max(hn::LoadU(d, column_max + x - 1), hn::LoadU(d, column_max + x)), hn::LoadU(d, column_max + x + 1));
    const auto fails = hn::Or((v - hn::Set(d, lo)) * hn::Set(d, scale) < hn::Set(d, threshold), v < largest_around);
    std::uint8_t bits[8] = {};  // StoreMaskBits writes up to 8 bytes
    hn::StoreMaskBits(d, hn::Not(fails), bits);
    std::uint64_t mask = 0;
    for (int k = 7; k >= 0; --k) mask = mask << 8 | bits[k];
    return mask & (hn::Lanes(d) >= 64 ? ~0ull : (1ull << hn::Lanes(d)) - 1);
}

// column_max[x] = the largest of above[x], row[x], below[x], for x in [0, width).
template <class D>
HWY_INLINE void max_of_three_rows(D d, const float* above, const float* row, const float* below, int x, float* column_max) {
    hn::StoreU(hn::Max(hn::Max(hn::LoadU(d, above + x), hn::LoadU(d, row + x)), hn::LoadU(d, below + x)), d, column_max + x);
}

LocalMaxima FindLocalMaxima(const float* HWY_RESTRICT padded, std::size_t stride, int rows, int cols, float lo, float scale,
                            float threshold, std::vector<float>& scratch) {
    const hn::CappedTag<float, 64> d;   // the passing pixels' bits fit a 64-bit word
    const hn::CappedTag<float, 1> one;  // the row's tail, a pixel at a time, by the same operations
    const int lanes = static_cast<int>(hn::Lanes(d));
    const int width = cols + 2;
    if (scratch.size() < static_cast<std::size_t>(width)) scratch.resize(width);
    float* const column_max = scratch.data();
    LocalMaxima maxima;
    for (int y = 1; y <= rows; ++y) {
        const float* above = padded + (y - 1) * stride;
        const float* row = padded + y * stride;
        const float* below = padded + (y + 1) * stride;
        // The 3 × 3 maximum as the column maxima first, then their maximum along the row.
        int x = 0;
        for (; x + lanes <= width; x += lanes) max_of_three_rows(d, above, row, below, x, column_max);
        for (; x < width; ++x) max_of_three_rows(one, above, row, below, x, column_max);
        // In order along the row: the sum is the same on every target. Branch-free up to the
        // bits: the maps have many pixels above the threshold, few local maxima.
        const auto add = [&](std::uint64_t bits, int x) {
            for (; bits != 0; bits &= bits - 1) {
                const float scaled = (row[x + __builtin_ctzll(bits)] - lo) * scale;
                maxima.sum += scaled;
                maxima.largest = std::max(maxima.largest, scaled);
                ++maxima.count;
            }
        };
        x = 1;
        for (; x + lanes <= cols + 1; x += lanes) add(passing(d, row, column_max, x, lo, scale, threshold), x);
        for (; x <= cols; ++x) add(passing(one, row, column_max, x, lo, scale, threshold), x);
    }
    return maxima;
}

}  // namespace saccade::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace saccade::cpu {

HWY_EXPORT(MinMax);
HWY_EXPORT(FindLocalMaxima);

void min_max(const float* map, std::size_t stride, int rows, int cols, float& lo, float& hi) {
    HWY_DYNAMIC_DISPATCH(MinMax)(map, stride, rows, cols, lo, hi);
}

LocalMaxima local_maxima(const float* padded, std::size_t stride, int rows, int cols, float lo, float scale, float threshold,
                         std::vector<float>& scratch) {
    return HWY_DYNAMIC_DISPATCH(FindLocalMaxima)(padded, stride, rows, cols, lo, scale, threshold, scratch);
}

}  // namespace saccade::cpu
#endif
