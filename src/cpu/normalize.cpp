#include <algorithm>
#include <limits>

#include <opencv2/core.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// A local maximum is at least as large as each of its 8 neighbours; outside the map there are
// none. Rows are padded by one pixel of −∞ so that the border needs no special case.
// m̄: mean of the local maxima at or above `threshold`, the global maximum excluded.
float mean_of_other_local_maxima(const cv::Mat& map, float threshold, cv::Mat& padded) {
    cv::copyMakeBorder(map, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(-std::numeric_limits<float>::infinity()));
    double sum = 0;
    float largest = 0;
    int count = 0;
    for (int y = 1; y <= map.rows; ++y) {
        const float* above = padded.ptr<float>(y - 1);
        const float* row = padded.ptr<float>(y);
        const float* below = padded.ptr<float>(y + 1);
        for (int x = 1; x <= map.cols; ++x) {
            const float v = row[x];
            if (v < threshold) continue;
            if (v < row[x - 1] || v < row[x + 1] || v < above[x - 1] || v < above[x] || v < above[x + 1] ||
                v < below[x - 1] || v < below[x] || v < below[x + 1])
                continue;
            sum += v;
            largest = std::max(largest, v);
            ++count;
        }
    }
    return count > 1 ? static_cast<float>((sum - largest) / (count - 1)) : 0.0f;
}

}  // namespace

void normalize(const cv::Mat& src, const NormalizeConfig& config, cv::Mat& dst) {
    CV_Assert(src.type() == CV_32F);
    double lo = 0, hi = 0;
    cv::minMaxLoc(src, &lo, &hi);
    if (!(hi > lo) || hi - lo < config.flat_range) {
        dst.create(src.size(), CV_32F);
        dst.setTo(0);
        return;
    }
    // Subtract first, then scale: the minimum becomes exactly 0 and nothing goes below it.
    cv::subtract(src, cv::Scalar(lo), dst);
    dst *= config.M / (hi - lo);
    thread_local cv::Mat padded;  // one per worker thread, kept from frame to frame
    const float m_bar = mean_of_other_local_maxima(dst, config.local_max_threshold * config.M, padded);
    dst *= (config.M - m_bar) * (config.M - m_bar);
}

}  // namespace saccade::cpu
