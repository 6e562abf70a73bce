// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/passes.hpp"

#include <algorithm>
#include <atomic>

#include <opencv2/core/utility.hpp>

#include "cpu/channels_row.hpp"

namespace saccade::cpu {

namespace {

// max over the frame of b + g + r, stripes in parallel.
int max_sum(const cv::Mat& bgr) {
    std::atomic<int> best = 0;
    cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& rows) {
        int stripe = 0;
        for (int y = rows.start; y < rows.end; ++y) stripe = std::max(stripe, max_sum_of_row(bgr.ptr<uchar>(y), bgr.cols));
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
