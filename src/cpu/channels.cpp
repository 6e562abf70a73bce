// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/passes.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>

namespace saccade::cpu {

namespace {

// The formula of the pass is written once, as a template over the number type: `float` for the
// scalar tail of a row, OpenCV's universal-intrinsic vector of floats for the rest (GCC cannot
// vectorise the stride-3 interleaved loads and stores of BGR8 → (I, RG, BY) itself). Each
// operation has the same IEEE result in both, so the vector and scalar paths agree bit for bit.
inline float splat(float, float v) { return v; }
inline float maximum(float a, float b) { return std::max(a, b); }
inline float absolute(float a) { return std::abs(a); }
inline float above(float a, float threshold) { return a > threshold ? 1.0f : 0.0f; }

#if CV_SIMD128
using cv::v_float32x4;
inline v_float32x4 splat(const v_float32x4&, float v) { return cv::v_setall_f32(v); }
// std::max(a, b) is (a < b) ? b : a; _mm_max_ps(x, y) is x > y ? x : y: swap the operands.
inline v_float32x4 maximum(const v_float32x4& a, const v_float32x4& b) { return cv::v_max(b, a); }
inline v_float32x4 absolute(const v_float32x4& a) { return cv::v_abs(a); }
inline v_float32x4 above(const v_float32x4& a, const v_float32x4& threshold) {
    return (a > threshold) & cv::v_setall_f32(1.0f);  // all-ones mask & 1.0f is 1.0f
}
#endif

// b, g, r in units of the 8-bit range divided by 255.
template <typename F>
inline void opponency(F b, F g, F r, F threshold, F& I, F& RG, F& BY) {
    const F half = splat(b, 0.5f), zero = splat(b, 0.0f);
    I = (r + g + b) * splat(b, 1.0f / 3.0f);
    // Branch-free: where I is under the threshold the normalised r, g, b are 0 and with them
    // R, G, B, Y.
    const F inv = above(I, threshold) / maximum(I, splat(b, 1e-30f));
    const F rn = r * inv, gn = g * inv, bn = b * inv;
    const F R = maximum(zero, rn - (gn + bn) * half);
    const F G = maximum(zero, gn - (rn + bn) * half);
    const F B = maximum(zero, bn - (rn + gn) * half);
    const F Y = maximum(zero, (rn + gn) * half - absolute(rn - gn) * half - bn);
    RG = R - G;
    BY = B - Y;
}

constexpr float scale = 1.0f / 255.0f;

void channels_row(const uchar* in, float* out, int cols, float threshold) {
    int x = 0;
#if CV_SIMD128
    const v_float32x4 vscale = cv::v_setall_f32(scale), vthreshold = cv::v_setall_f32(threshold);
    for (; x + 16 <= cols; x += 16) {
        cv::v_uint8x16 b8, g8, r8;
        cv::v_load_deinterleave(in + 3 * x, b8, g8, r8);
        cv::v_uint16x8 b16[2], g16[2], r16[2];
        cv::v_expand(b8, b16[0], b16[1]);
        cv::v_expand(g8, g16[0], g16[1]);
        cv::v_expand(r8, r16[0], r16[1]);
        for (int h = 0; h < 2; ++h) {
            cv::v_uint32x4 b32[2], g32[2], r32[2];
            cv::v_expand(b16[h], b32[0], b32[1]);
            cv::v_expand(g16[h], g32[0], g32[1]);
            cv::v_expand(r16[h], r32[0], r32[1]);
            for (int q = 0; q < 2; ++q) {
                const v_float32x4 b = cv::v_cvt_f32(cv::v_reinterpret_as_s32(b32[q])) * vscale;
                const v_float32x4 g = cv::v_cvt_f32(cv::v_reinterpret_as_s32(g32[q])) * vscale;
                const v_float32x4 r = cv::v_cvt_f32(cv::v_reinterpret_as_s32(r32[q])) * vscale;
                v_float32x4 I, RG, BY;
                opponency(b, g, r, vthreshold, I, RG, BY);
                cv::v_store_interleave(out + 3 * (x + 8 * h + 4 * q), I, RG, BY);
            }
        }
    }
#endif
    for (; x < cols; ++x) {
        const uchar* p = in + 3 * x;
        float I, RG, BY;
        opponency(p[0] * scale, p[1] * scale, p[2] * scale, threshold, I, RG, BY);
        out[3 * x] = I;
        out[3 * x + 1] = RG;
        out[3 * x + 2] = BY;
    }
}

// max of b + g + r over rows [rows.start, rows.end) of the frame.
int max_sum(const cv::Mat& bgr, cv::Range rows) {
    int best = 0;
#if CV_SIMD128
    cv::v_uint16x8 vbest = cv::v_setzero_u16();
#endif
    for (int y = rows.start; y < rows.end; ++y) {
        const uchar* row = bgr.ptr<uchar>(y);
        int x = 0;
#if CV_SIMD128
        for (; x + 16 <= bgr.cols; x += 16) {
            cv::v_uint8x16 b, g, r;
            cv::v_load_deinterleave(row + 3 * x, b, g, r);
            cv::v_uint16x8 b0, b1, g0, g1, r0, r1;
            cv::v_expand(b, b0, b1);
            cv::v_expand(g, g0, g1);
            cv::v_expand(r, r0, r1);
            vbest = cv::v_max(vbest, cv::v_max(b0 + g0 + r0, b1 + g1 + r1));  // ≤ 765: no overflow
        }
#endif
        for (; x < bgr.cols; ++x) best = std::max(best, row[3 * x] + row[3 * x + 1] + row[3 * x + 2]);
    }
#if CV_SIMD128
    best = std::max(best, static_cast<int>(cv::v_reduce_max(vbest)));
#endif
    return best;
}

// max over the frame of b + g + r, stripes in parallel.
int max_sum(const cv::Mat& bgr) {
    std::atomic<int> best = 0;
    cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& rows) {
        const int stripe = max_sum(bgr, rows);
        for (int seen = best.load(); stripe > seen && !best.compare_exchange_weak(seen, stripe);) {
        }
    });
    return best.load();
}

}  // namespace

void channels(const cv::Mat& bgr, const ChannelsConfig& config, cv::Mat& irgby) {
    CV_Assert(bgr.type() == CV_8UC3);
    irgby.create(bgr.size(), CV_32FC3);
    // max(I) first: the hue threshold is relative to the brightest pixel of the frame.
    const float threshold = config.intensity_threshold * static_cast<float>(max_sum(bgr)) / (3.0f * 255.0f);
    // A few stripes per thread rather than one per row: the rows are short work.
    cv::parallel_for_(
        cv::Range(0, bgr.rows),
        [&](const cv::Range& rows) {
            for (int y = rows.start; y < rows.end; ++y) channels_row(bgr.ptr<uchar>(y), irgby.ptr<float>(y), bgr.cols, threshold);
        },
        std::max(1, cv::getNumThreads()) * 4.0);
}

}  // namespace saccade::cpu
