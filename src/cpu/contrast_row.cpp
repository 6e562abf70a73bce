// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Compiled once per SIMD target by Highway's foreach_target.h (the file includes itself).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/contrast_row.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "cpu/contrast_row.hpp"

HWY_BEFORE_NAMESPACE();
namespace saccade::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// |d|, or std::max(±d, 0): x86's max(x, y) is x > y ? x : y, so Max(0, v) is (v < 0) ? 0 : v.
template <class D, class V>
HWY_INLINE V contrast_of(D d, V v, Contrast contrast) {
    if (contrast == Contrast::absolute) return hn::Abs(v);
    return hn::Max(hn::Zero(d), contrast == Contrast::on ? v : hn::Neg(v));
}

// Lanes(d) pixels of plane `plane` from `in` (`channels` floats a pixel: 1 or 3).
template <class D>
HWY_INLINE hn::Vec<D> plane_of(D d, const float* HWY_RESTRICT in, int channels, int plane) {
    if (channels == 1) return hn::LoadU(d, in);
    hn::Vec<D> v[3];
    hn::LoadInterleaved3(d, in, v[0], v[1], v[2]);
    return v[plane];
}

void ContrastRow(const float* HWY_RESTRICT difference, int channels, int plane, Contrast contrast, float* HWY_RESTRICT feature,
                 int cols) {
    const hn::ScalableTag<float> d;
    const hn::CappedTag<float, 1> one;  // the row's tail, a pixel at a time, by the same operations
    const int lanes = static_cast<int>(hn::Lanes(d));
    int x = 0;
    for (; x + lanes <= cols; x += lanes)
        hn::StoreU(contrast_of(d, plane_of(d, difference + channels * x, channels, plane), contrast), d, feature + x);
    for (; x < cols; ++x)
        hn::StoreU(contrast_of(one, plane_of(one, difference + channels * x, channels, plane), contrast), one, feature + x);
}

}  // namespace saccade::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace saccade::cpu {

HWY_EXPORT(ContrastRow);

void contrast_row(const float* difference, int channels, int plane, Contrast contrast, float* feature, int cols) {
    HWY_DYNAMIC_DISPATCH(ContrastRow)(difference, channels, plane, contrast, feature, cols);
}

}  // namespace saccade::cpu
#endif
