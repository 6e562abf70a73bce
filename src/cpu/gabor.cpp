// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// One formula for the vector body and the scalar tail of a row: F is float or OpenCV's
// universal-intrinsic vector of floats, with the same IEEE operations in both.
template <typename F>
F load(const float* p);
template <>
inline float load<float>(const float* p) {
    return *p;
}
inline void store(float* p, float v) { *p = v; }
template <typename F>
F splat(float v);
template <>
inline float splat<float>(float v) {
    return v;
}
#if CV_SIMD128
template <>
inline cv::v_float32x4 load<cv::v_float32x4>(const float* p) {
    return cv::v_load(p);
}
inline void store(float* p, const cv::v_float32x4& v) { cv::v_store(p, v); }
template <>
inline cv::v_float32x4 splat<cv::v_float32x4>(float v) {
    return cv::v_setall_f32(v);
}
#endif

template <int R>
struct Taps {
    std::array<float, R + 1> row_cos, row_sin, envelope, col_cos, col_sin, col_dc;
};

// Along x, from a row padded by R on each side (p points at the pixel): the real and imaginary
// parts of the complex row filter u, and the Gaussian g of the DC term.
// RowSin, ColSin: whether the sine taps along x, along y are not all zero; where they are, their
// terms are left out, which changes no result (they would add exact zeros).
template <typename F, int R, bool RowSin>
inline void row_filter(const float* p, const Taps<R>& t, float* a, float* b, float* d) {
    const F centre = load<F>(p);
    F re = splat<F>(t.row_cos[0]) * centre, im = splat<F>(0.0f), dc = splat<F>(t.envelope[0]) * centre;
    for (int j = 1; j <= R; ++j) {
        const F right = load<F>(p + j), left = load<F>(p - j);
        const F sum = right + left;
        re = re + splat<F>(t.row_cos[j]) * sum;
        if constexpr (RowSin) im = im + splat<F>(t.row_sin[j]) * (right - left);
        dc = dc + splat<F>(t.envelope[j]) * sum;
    }
    store(a, re);
    if constexpr (RowSin) store(b, im);
    store(d, dc);
}

// Along y, rows[R + dy] being the row-filtered planes at offset dy: the complex column filter v
// applied to (a + i·b), less the DC term; even = real part, odd = imaginary part.
template <typename F, int R, bool RowSin, bool ColSin>
inline void column_filter(const std::array<const float*, 2 * R + 1>& a, const std::array<const float*, 2 * R + 1>& b,
                          const std::array<const float*, 2 * R + 1>& d, int x, const Taps<R>& t, float* even, float* odd) {
    const F c0 = splat<F>(t.col_cos[0]);
    F re = c0 * load<F>(a[R] + x), im = splat<F>(0.0f), dc = splat<F>(t.col_dc[0]) * load<F>(d[R] + x);
    if constexpr (RowSin) im = c0 * load<F>(b[R] + x);
    for (int j = 1; j <= R; ++j) {
        const F a_plus = load<F>(a[R + j] + x), a_minus = load<F>(a[R - j] + x);
        const F c = splat<F>(t.col_cos[j]), s = splat<F>(t.col_sin[j]);
        if constexpr (RowSin) {
            const F b_plus = load<F>(b[R + j] + x), b_minus = load<F>(b[R - j] + x);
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
        dc = dc + splat<F>(t.col_dc[j]) * (load<F>(d[R + j] + x) + load<F>(d[R - j] + x));
    }
    store(even + x, re - dc);
    store(odd + x, im);
}

#if CV_SIMD128
using Vector = cv::v_float32x4;
constexpr int lanes = 4;
#endif

// Per worker thread, kept from frame to frame (grown to the largest level seen): the three
// row-filtered planes and one padded row.
thread_local std::vector<float> storage;

// Correlation with reflect-101 borders, as cv::filter2D with the 2-D kernels does.
template <int R, bool RowSin = true, bool ColSin = true>
void gabor_separable(const cv::Mat& intensity, const model::GaborKernels::Separable& s, const std::vector<float>& envelope,
                     cv::Mat& even, cv::Mat& odd) {
    Taps<R> t;
    for (int j = 0; j <= R; ++j) {
        t.row_cos[j] = s.row_cos[j];
        t.row_sin[j] = s.row_sin[j];
        t.envelope[j] = envelope[j];
        t.col_cos[j] = s.col_cos[j];
        t.col_sin[j] = s.col_sin[j];
        t.col_dc[j] = s.col_dc[j];
    }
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
#if CV_SIMD128
        for (; x + lanes <= cols; x += lanes) row_filter<Vector, R, RowSin>(padded + R + x, t, a + x, b + x, d + x);
#endif
        for (; x < cols; ++x) row_filter<float, R, RowSin>(padded + R + x, t, a + x, b + x, d + x);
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
#if CV_SIMD128
        for (; x + lanes <= cols; x += lanes) column_filter<Vector, R, RowSin, ColSin>(a, b, d, x, t, e, o);
#endif
        for (; x < cols; ++x) column_filter<float, R, RowSin, ColSin>(a, b, d, x, t, e, o);
    }
}

}  // namespace

void gabor(const cv::Mat& intensity, const model::GaborKernels& kernels, int theta, cv::Mat& energy, cv::Mat& scratch) {
    // Correlation (no kernel flip), reflect-101 borders: the shader does the same. The separable
    // form takes about a third of the multiplications of the 9×9 kernels.
    const int radius = kernels.even[theta].rows / 2;
    const bool separable = static_cast<int>(kernels.separable.size()) > theta && intensity.type() == CV_32F &&
                           static_cast<int>(kernels.envelope.size()) == radius + 1;
    auto nonzero = [](const std::vector<float>& taps) {
        return std::any_of(taps.begin(), taps.end(), [](float v) { return v != 0.0f; });
    };
    const model::GaborKernels::Separable* s = separable ? &kernels.separable[theta] : nullptr;
    if (s && radius == 4) {
        // The default 9×9; at 0° and 90° it has sine taps along one axis only.
        const bool row_sin = nonzero(s->row_sin), col_sin = nonzero(s->col_sin);
        if (row_sin && col_sin) gabor_separable<4, true, true>(intensity, *s, kernels.envelope, energy, scratch);
        else if (row_sin) gabor_separable<4, true, false>(intensity, *s, kernels.envelope, energy, scratch);
        else if (col_sin) gabor_separable<4, false, true>(intensity, *s, kernels.envelope, energy, scratch);
        else gabor_separable<4, false, false>(intensity, *s, kernels.envelope, energy, scratch);
    } else {
        switch (s ? radius : 0) {
            case 1: gabor_separable<1>(intensity, *s, kernels.envelope, energy, scratch); break;
            case 2: gabor_separable<2>(intensity, *s, kernels.envelope, energy, scratch); break;
            case 3: gabor_separable<3>(intensity, *s, kernels.envelope, energy, scratch); break;
            case 5: gabor_separable<5>(intensity, *s, kernels.envelope, energy, scratch); break;
            case 6: gabor_separable<6>(intensity, *s, kernels.envelope, energy, scratch); break;
            case 7: gabor_separable<7>(intensity, *s, kernels.envelope, energy, scratch); break;
            default:  // larger kernels (up to 31×31), or kernels without the separable form
                cv::filter2D(intensity, energy, CV_32F, kernels.even[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
                cv::filter2D(intensity, scratch, CV_32F, kernels.odd[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
        }
    }
    cv::magnitude(energy, scratch, energy);
}

}  // namespace saccade::cpu
