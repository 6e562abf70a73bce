// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// min and max of a CV_32F map.
void min_max(const cv::Mat& map, float& lo, float& hi) {
    lo = std::numeric_limits<float>::infinity();
    hi = -lo;
#if CV_SIMD128
    cv::v_float32x4 vlo = cv::v_setall_f32(lo), vhi = cv::v_setall_f32(hi);
#endif
    for (int y = 0; y < map.rows; ++y) {
        const float* row = map.ptr<float>(y);
        int x = 0;
#if CV_SIMD128
        for (; x + 4 <= map.cols; x += 4) {
            const cv::v_float32x4 v = cv::v_load(row + x);
            vlo = cv::v_min(vlo, v);
            vhi = cv::v_max(vhi, v);
        }
#endif
        for (; x < map.cols; ++x) {
            lo = std::min(lo, row[x]);
            hi = std::max(hi, row[x]);
        }
    }
#if CV_SIMD128
    lo = std::min(lo, cv::v_reduce_min(vlo));
    hi = std::max(hi, cv::v_reduce_max(vhi));
#endif
}

// A local maximum is at least as large as each of its 8 neighbours; outside the map there are
// none. `padded` holds the map, before scaling, with a one-pixel frame of −∞, so that the border
// needs no special case. m̄: mean of the scaled values (x − lo)·scale of the local maxima whose
// scaled value is at or above `threshold`, the global maximum excluded. The maxima are found on
// the map before scaling: scaling cannot change them in exact arithmetic, but its rounding can
// make two neighbours equal and so add a local maximum, which moved m̄ by several per cent
// between backends that round the scale apart.
float mean_of_other_local_maxima(const cv::Mat& padded, float lo, float scale, float threshold) {
    const int rows = padded.rows - 2, cols = padded.cols - 2;
    double sum = 0;
    float largest = 0;
    int count = 0;
    for (int y = 1; y <= rows; ++y) {
        const float* above = padded.ptr<float>(y - 1);
        const float* row = padded.ptr<float>(y);
        const float* below = padded.ptr<float>(y + 1);
        auto add = [&](float v) {
            const float scaled = (v - lo) * scale;
            sum += scaled;
            largest = std::max(largest, scaled);
            ++count;
        };
        auto visit = [&](int x) {
            const float v = row[x];
            if ((v - lo) * scale < threshold) return;
            if (v < row[x - 1] || v < row[x + 1] || v < above[x - 1] || v < above[x] || v < above[x + 1] ||
                v < below[x - 1] || v < below[x] || v < below[x + 1])
                return;
            add(v);
        };
        int x = 1;
#if CV_SIMD128
        // Four pixels at a time, the same test: the scaled value at or above the threshold, and
        // v ≥ the largest of its 3×3 neighbourhood (the same as not below any of the 8
        // neighbours, the maps holding no NaN); the pixels that pass are added in order.
        const cv::v_float32x4 vthreshold = cv::v_setall_f32(threshold), vlo = cv::v_setall_f32(lo),
                              vscale = cv::v_setall_f32(scale);
        auto max3 = [](const float* p) { return cv::v_max(cv::v_max(cv::v_load(p - 1), cv::v_load(p)), cv::v_load(p + 1)); };
        for (; x + 4 <= cols + 1; x += 4) {
            const cv::v_float32x4 v = cv::v_load(row + x);
            const cv::v_float32x4 largest_around = cv::v_max(cv::v_max(max3(above + x), max3(row + x)), max3(below + x));
            const cv::v_float32x4 fails = ((v - vlo) * vscale < vthreshold) | (v < largest_around);
            // Bit k set: pixel x + k passes. Branch-free up to here: the maps have many pixels
            // above the threshold, few local maxima.
            for (int passing = ~cv::v_signmask(fails) & 0xf; passing != 0; passing &= passing - 1)
                add(row[x + __builtin_ctz(static_cast<unsigned>(passing))]);
        }
#endif
        for (; x <= cols; ++x) visit(x);
    }
    return count > 1 ? static_cast<float>((sum - largest) / (count - 1)) : 0.0f;
}

// Per worker thread, kept from frame to frame: the padded map, grown to the largest map seen.
thread_local std::vector<float> padded_storage;

}  // namespace

Normalisation maxima_normalisation(const cv::Mat& src, const NormalizeConfig& config) {
    CV_Assert(src.type() == CV_32F);
    float lo_f = 0, hi_f = 0;
    min_max(src, lo_f, hi_f);
    const double lo = lo_f, hi = hi_f;
    if (!(hi > lo) || hi - lo < config.flat_range) return {};
    const int rows = src.rows, cols = src.cols;
    const std::size_t needed = static_cast<std::size_t>(rows + 2) * static_cast<std::size_t>(cols + 2);
    if (padded_storage.size() < needed) padded_storage.resize(needed);
    cv::Mat padded(rows + 2, cols + 2, CV_32F, padded_storage.data());
    constexpr float minus_infinity = -std::numeric_limits<float>::infinity();
    std::fill_n(padded.ptr<float>(0), cols + 2, minus_infinity);
    std::fill_n(padded.ptr<float>(rows + 1), cols + 2, minus_infinity);
    for (int y = 0; y < rows; ++y) {
        float* out = padded.ptr<float>(y + 1);
        out[0] = out[cols + 1] = minus_infinity;
        std::copy_n(src.ptr<float>(y), cols, out + 1);
    }
    // Subtract first, then scale: the minimum becomes exactly 0 and nothing goes below it. The
    // same float operations as subtract(src, lo) followed by *= M / (hi − lo), then by the factor.
    const float scale = static_cast<float>(config.ceiling / (hi - lo));
    const float m_bar = mean_of_other_local_maxima(padded, lo_f, scale, config.local_max_threshold * config.ceiling);
    return {lo_f, scale, (config.ceiling - m_bar) * (config.ceiling - m_bar)};
}

void normalize(const cv::Mat& measured, const cv::Mat& map, const NormalizeConfig& config, cv::Mat& dst) {
    CV_Assert(map.type() == CV_32F);
    if (config.method == NormalizeMethod::iterative) {
        if (&dst != &map) map.copyTo(dst);
        normalize_iterative(dst, config);
        return;
    }
    const Normalisation N = maxima_normalisation(measured, config);
    dst.create(map.size(), CV_32F);
    for (int y = 0; y < map.rows; ++y) {
        const float* in = map.ptr<float>(y);
        float* out = dst.ptr<float>(y);
        for (int x = 0; x < map.cols; ++x) out[x] = ((in[x] - N.lo) * N.scale) * N.factor;
    }
}

}  // namespace saccade::cpu
