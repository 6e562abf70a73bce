#include <algorithm>
#include <limits>

#include <opencv2/core.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// A local maximum is at least as large as each of its 8 neighbours; outside the map there are
// none. Rows are padded by one pixel of −∞ so that the border needs no special case.
// m̄: mean of the scaled values of the local maxima at or above `threshold`, the global maximum
// excluded. The maxima are found on the map before scaling (`padded`): scaling cannot change
// them in exact arithmetic, but its rounding can make two neighbours equal and so add a local
// maximum, which moved m̄ by several per cent between backends that round the scale apart.
float mean_of_other_local_maxima(const cv::Mat& padded, const cv::Mat& scaled, float threshold) {
    double sum = 0;
    float largest = 0;
    int count = 0;
    for (int y = 1; y <= scaled.rows; ++y) {
        const float* above = padded.ptr<float>(y - 1);
        const float* row = padded.ptr<float>(y);
        const float* below = padded.ptr<float>(y + 1);
        const float* values = scaled.ptr<float>(y - 1);
        for (int x = 1; x <= scaled.cols; ++x) {
            const float value = values[x - 1];
            if (value < threshold) continue;
            const float v = row[x];
            if (v < row[x - 1] || v < row[x + 1] || v < above[x - 1] || v < above[x] || v < above[x + 1] ||
                v < below[x - 1] || v < below[x] || v < below[x + 1])
                continue;
            sum += value;
            largest = std::max(largest, value);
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
    thread_local cv::Mat padded;  // one per worker thread, kept from frame to frame
    cv::copyMakeBorder(src, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(-std::numeric_limits<float>::infinity()));
    // Subtract first, then scale: the minimum becomes exactly 0 and nothing goes below it.
    cv::subtract(src, cv::Scalar(lo), dst);
    dst *= config.M / (hi - lo);
    const float m_bar = mean_of_other_local_maxima(padded, dst, config.local_max_threshold * config.M);
    dst *= (config.M - m_bar) * (config.M - m_bar);
}

}  // namespace saccade::cpu
