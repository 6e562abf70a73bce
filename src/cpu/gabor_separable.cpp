// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Compiled once per SIMD target by Highway's foreach_target.h (the file includes itself), with
// -ffp-contract=off (src/CMakeLists.txt), so that every target rounds as the others do.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "cpu/gabor_separable.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <algorithm>
#include <array>
#include <vector>

#include <hwy/highway.h>

#include "cpu/gabor_separable.hpp"

HWY_BEFORE_NAMESPACE();
namespace saccade::cpu::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <int R>
struct Taps {
    std::array<float, R + 1> row_cos, row_sin, envelope, col_cos, col_sin, col_dc;
};

// Along x, from a row padded by R on each side (p points at the pixel): the real and imaginary
// parts of the complex row filter u, and the Gaussian g of the DC term.
// RowSin, ColSin: whether the sine taps along x, along y are not all zero; where they are, their
// terms are left out, which changes no result (they would add exact zeros).
template <class D, int R, bool RowSin>
HWY_INLINE void row_filter(D df, const float* p, const Taps<R>& t, float* a, float* b, float* d) {
    const auto centre = hn::LoadU(df, p);
    auto re = hn::Set(df, t.row_cos[0]) * centre, im = hn::Set(df, 0.0f), dc = hn::Set(df, t.envelope[0]) * centre;
    for (int j = 1; j <= R; ++j) {
        const auto right = hn::LoadU(df, p + j), left = hn::LoadU(df, p - j);
        const auto sum = right + left;
        re = re + hn::Set(df, t.row_cos[j]) * sum;
        if constexpr (RowSin) im = im + hn::Set(df, t.row_sin[j]) * (right - left);
        dc = dc + hn::Set(df, t.envelope[j]) * sum;
    }
    hn::StoreU(re, df, a);
    if constexpr (RowSin) hn::StoreU(im, df, b);
    hn::StoreU(dc, df, d);
}

// Along y, rows[R + dy] being the row-filtered planes at offset dy: the complex column filter v
// applied to (a + i·b), less the DC term; even = real part, odd = imaginary part.
template <class D, int R, bool RowSin, bool ColSin>
HWY_INLINE void column_filter(D df, const std::array<const float*, 2 * R + 1>& a, const std::array<const float*, 2 * R + 1>& b,
                          const std::array<const float*, 2 * R + 1>& d, int x, const Taps<R>& t, float* even, float* odd) {
    const auto c0 = hn::Set(df, t.col_cos[0]);
    auto re = c0 * hn::LoadU(df, a[R] + x), im = hn::Set(df, 0.0f), dc = hn::Set(df, t.col_dc[0]) * hn::LoadU(df, d[R] + x);
    if constexpr (RowSin) im = c0 * hn::LoadU(df, b[R] + x);
    for (int j = 1; j <= R; ++j) {
        const auto a_plus = hn::LoadU(df, a[R + j] + x), a_minus = hn::LoadU(df, a[R - j] + x);
        const auto c = hn::Set(df, t.col_cos[j]), s = hn::Set(df, t.col_sin[j]);
        if constexpr (RowSin) {
            const auto b_plus = hn::LoadU(df, b[R + j] + x), b_minus = hn::LoadU(df, b[R - j] + x);
            if constexpr (ColSin) {
                re = re + c * (a_plus + a_minus) - s * (b_plus - b_minus);
                im = im + c * (b_plus + b_minus) + s * (a_plus - a_minus);
            } else {
                re = re + c * (a_plus + a_minus);
                im = im + c * (b_plus + b_minus);
            }
        } else {
            re = re + c * (a_plus + a_minus);
            if constexpr (ColSin) im = im + s * (a_plus - a_minus);
        }
        dc = dc + hn::Set(df, t.col_dc[j]) * (hn::LoadU(df, d[R + j] + x) + hn::LoadU(df, d[R - j] + x));
    }
    hn::StoreU(re - dc, df, even + x);
    hn::StoreU(im, df, odd + x);
}

// Correlation with reflect-101 borders, as cv::filter2D with the 2-D kernels does: the rows
// through the row filter into three planes, then the columns.
template <int R, bool RowSin = true, bool ColSin = true>
void separable(const cv::Mat& intensity, const model::GaborKernels::Separable& s, const std::vector<float>& envelope,
               cv::Mat& even, cv::Mat& odd, std::vector<float>& storage) {
    Taps<R> t;
    for (int j = 0; j <= R; ++j) {
        t.row_cos[j] = s.row_cos[j];
        t.row_sin[j] = s.row_sin[j];
        t.envelope[j] = envelope[j];
        t.col_cos[j] = s.col_cos[j];
        t.col_sin[j] = s.col_sin[j];
        t.col_dc[j] = s.col_dc[j];
    }
    const hn::ScalableTag<float> df;
    const hn::CappedTag<float, 1> one;  // a row's tail, a pixel at a time, by the same operations
    const int lanes = static_cast<int>(hn::Lanes(df));
    const int rows = intensity.rows, cols = intensity.cols;
    const std::size_t plane = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
    if (storage.size() < 3 * plane + cols + 2 * R) storage.resize(3 * plane + cols + 2 * R);
    float* const A = storage.data();
    float* const B = A + plane;
    float* const D = B + plane;
    float* const padded = D + plane;
    for (int y = 0; y < rows; ++y) {
        const float* in = intensity.ptr<float>(y);
        std::copy(in, in + cols, padded + R);
        for (int j = 1; j <= R; ++j) {
            padded[R - j] = in[cv::borderInterpolate(-j, cols, cv::BORDER_REFLECT_101)];
            padded[R + cols - 1 + j] = in[cv::borderInterpolate(cols - 1 + j, cols, cv::BORDER_REFLECT_101)];
        }
        float *a = A + y * cols, *b = B + y * cols, *d = D + y * cols;
        int x = 0;
        for (; x + lanes <= cols; x += lanes) row_filter<decltype(df), R, RowSin>(df, padded + R + x, t, a + x, b + x, d + x);
        for (; x < cols; ++x) row_filter<decltype(one), R, RowSin>(one, padded + R + x, t, a + x, b + x, d + x);
    }
    even.create(intensity.size(), CV_32F);
    odd.create(intensity.size(), CV_32F);
    std::array<const float*, 2 * R + 1> a, b, d;
    for (int y = 0; y < rows; ++y) {
        for (int dy = -R; dy <= R; ++dy) {
            const std::size_t offset = static_cast<std::size_t>(cv::borderInterpolate(y + dy, rows, cv::BORDER_REFLECT_101)) * cols;
            a[R + dy] = A + offset;
            b[R + dy] = B + offset;
            d[R + dy] = D + offset;
        }
        float* e = even.ptr<float>(y);
        float* o = odd.ptr<float>(y);
        int x = 0;
        for (; x + lanes <= cols; x += lanes) column_filter<decltype(df), R, RowSin, ColSin>(df, a, b, d, x, t, e, o);
        for (; x < cols; ++x) column_filter<decltype(one), R, RowSin, ColSin>(one, a, b, d, x, t, e, o);
    }
}

bool GaborSeparable(const cv::Mat& intensity, const model::GaborKernels::Separable& s, const std::vector<float>& envelope,
                    int radius, cv::Mat& even, cv::Mat& odd, std::vector<float>& storage) {
    const auto nonzero = [](const std::vector<float>& taps) {
        return std::any_of(taps.begin(), taps.end(), [](float v) { return v != 0.0f; });
    };
    switch (radius) {
        case 1: separable<1>(intensity, s, envelope, even, odd, storage); return true;
        case 2: separable<2>(intensity, s, envelope, even, odd, storage); return true;
        case 3: separable<3>(intensity, s, envelope, even, odd, storage); return true;
        case 4: {
            // The default 9×9; at 0° and 90° it has sine taps along one axis only.
            const bool row_sin = nonzero(s.row_sin), col_sin = nonzero(s.col_sin);
            if (row_sin && col_sin) separable<4, true, true>(intensity, s, envelope, even, odd, storage);
            else if (row_sin) separable<4, true, false>(intensity, s, envelope, even, odd, storage);
            else if (col_sin) separable<4, false, true>(intensity, s, envelope, even, odd, storage);
            else separable<4, false, false>(intensity, s, envelope, even, odd, storage);
            return true;
        }
        case 5: separable<5>(intensity, s, envelope, even, odd, storage); return true;
        case 6: separable<6>(intensity, s, envelope, even, odd, storage); return true;
        case 7: separable<7>(intensity, s, envelope, even, odd, storage); return true;
        default: return false;
    }
}

}  // namespace saccade::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace saccade::cpu {

HWY_EXPORT(GaborSeparable);

bool gabor_separable(const cv::Mat& intensity, const model::GaborKernels::Separable& s, const std::vector<float>& envelope,
                     int radius, cv::Mat& even, cv::Mat& odd, std::vector<float>& storage) {
    return HWY_DYNAMIC_DISPATCH(GaborSeparable)(intensity, s, envelope, radius, even, odd, storage);
}

}  // namespace saccade::cpu
#endif
