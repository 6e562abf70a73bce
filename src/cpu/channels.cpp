// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/passes.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/core/utility.hpp>

#include "cpu/channels_row.hpp"

namespace saccade::cpu {

namespace {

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
