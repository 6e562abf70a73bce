// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Compiled once per SIMD target by Highway's foreach_target.h (the file includes itself), with
// -ffp-contract=off (src/CMakeLists.txt): no target fuses a multiply and an add, so every one
// rounds as the others do.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/channels_row.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <algorithm>

#include <hwy/highway.h>

#include "cpu/channels_row.hpp"

HWY_BEFORE_NAMESPACE();
namespace saccade::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// std::max(a, b) is (a < b) ? b : a; x86's max(x, y) is x > y ? x : y: swap the operands.
template <class V>
HWY_INLINE V maximum(V a, V b) {
    return hn::Max(b, a);
}

// Lanes(d) pixels from `in` (BGR8) to `out` (I, RG, BY), in units of the 8-bit range / 255.
template <class D>
HWY_INLINE void opponency(D d, const std::uint8_t* HWY_RESTRICT in, float* HWY_RESTRICT out, float threshold) {
    const hn::Rebind<std::uint8_t, D> d8;
    const hn::Rebind<std::int32_t, D> d32;
    hn::Vec<decltype(d8)> b8, g8, r8;
    hn::LoadInterleaved3(d8, in, b8, g8, r8);
    const auto scale = hn::Set(d, 1.0f / 255.0f);
    const auto b = hn::ConvertTo(d, hn::PromoteTo(d32, b8)) * scale;
    const auto g = hn::ConvertTo(d, hn::PromoteTo(d32, g8)) * scale;
    const auto r = hn::ConvertTo(d, hn::PromoteTo(d32, r8)) * scale;
    const auto half = hn::Set(d, 0.5f), zero = hn::Zero(d);
    const auto I = (r + g + b) * hn::Set(d, 1.0f / 3.0f);
    // Branch-free: where I is under the threshold the normalised r, g, b are 0 and with them
    // R, G, B, Y.
    const auto inv = hn::IfThenElseZero(I > hn::Set(d, threshold), hn::Set(d, 1.0f)) / maximum(I, hn::Set(d, 1e-30f));
    const auto rn = r * inv, gn = g * inv, bn = b * inv;
    const auto R = maximum(zero, rn - (gn + bn) * half);
    const auto G = maximum(zero, gn - (rn + bn) * half);
    const auto B = maximum(zero, bn - (rn + gn) * half);
    const auto Y = maximum(zero, (rn + gn) * half - hn::Abs(rn - gn) * half - bn);
    hn::StoreInterleaved3(I, R - G, B - Y, d, out);
}

void ChannelsRow(const std::uint8_t* HWY_RESTRICT bgr, float* HWY_RESTRICT irgby, int cols, float threshold) {
    const hn::ScalableTag<float> d;
    const int lanes = static_cast<int>(hn::Lanes(d));
    int x = 0;
    for (; x + lanes <= cols; x += lanes) opponency(d, bgr + 3 * x, irgby + 3 * x, threshold);
    const hn::CappedTag<float, 1> one;  // the row's tail, a pixel at a time, by the same operations
    for (; x < cols; ++x) opponency(one, bgr + 3 * x, irgby + 3 * x, threshold);
}

int MaxSumOfRow(const std::uint8_t* HWY_RESTRICT bgr, int cols) {
    const hn::ScalableTag<std::uint16_t> d16;
    const hn::Rebind<std::uint8_t, decltype(d16)> d8;
    const int lanes = static_cast<int>(hn::Lanes(d16));
    auto best = hn::Zero(d16);
    int x = 0;
    for (; x + lanes <= cols; x += lanes) {
        hn::Vec<decltype(d8)> b, g, r;
        hn::LoadInterleaved3(d8, bgr + 3 * x, b, g, r);
        best = hn::Max(best, hn::PromoteTo(d16, b) + hn::PromoteTo(d16, g) + hn::PromoteTo(d16, r));  // ≤ 765: no overflow
    }
    int tail = 0;
    for (; x < cols; ++x) tail = std::max(tail, bgr[3 * x] + bgr[3 * x + 1] + bgr[3 * x + 2]);
    return std::max(tail, static_cast<int>(hn::GetLane(hn::MaxOfLanes(d16, best))));
}

}  // namespace saccade::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace saccade::cpu {

HWY_EXPORT(ChannelsRow);
HWY_EXPORT(MaxSumOfRow);

void channels_row(const std::uint8_t* bgr, float* irgby, int cols, float threshold) {
    HWY_DYNAMIC_DISPATCH(ChannelsRow)(bgr, irgby, cols, threshold);
}

int max_sum_of_row(const std::uint8_t* bgr, int cols) { return HWY_DYNAMIC_DISPATCH(MaxSumOfRow)(bgr, cols); }

}  // namespace saccade::cpu
#endif
