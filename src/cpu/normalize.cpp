// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>

#include "cpu/local_maxima.hpp"
#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// Per worker thread, kept from frame to frame: the padded map, grown to the largest map seen, and
// the local-maxima scan's row of column maxima.
thread_local std::vector<float> padded_storage, column_maxima;

// A local maximum is at least as large as each of its 8 neighbours; outside the map there are
// none. `padded` holds the map, before scaling, with a one-pixel frame of −∞, so that the border
// needs no special case. m̄: mean of the scaled values (x − lo)·scale of the local maxima whose
// scaled value is at or above `threshold`, the global maximum excluded. The maxima are found on
// the map before scaling: scaling cannot change them in exact arithmetic, but its rounding can
// make two neighbours equal and so add a local maximum, which moved m̄ by several per cent
// between backends that round the scale apart.
float mean_of_other_local_maxima(const cv::Mat& padded, float lo, float scale, float threshold) {
    const LocalMaxima maxima =
        local_maxima(padded.ptr<float>(), padded.step1(), padded.rows - 2, padded.cols - 2, lo, scale, threshold, column_maxima);
    return maxima.count > 1 ? static_cast<float>((maxima.sum - maxima.largest) / (maxima.count - 1)) : 0.0f;
}

}  // namespace

Normalisation maxima_normalisation(const cv::Mat& src, const NormalizeConfig& config) {
    CV_Assert(src.type() == CV_32F);
    float lo_f = 0, hi_f = 0;
    min_max(src.ptr<float>(), src.step1(), src.rows, src.cols, lo_f, hi_f);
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
