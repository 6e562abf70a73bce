#include <algorithm>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

bool is_local_max(const cv::Mat& map, int x, int y) {
    const float v = map.at<float>(y, x);
    for (int dy = -1; dy <= 1; ++dy) {
        const int yy = y + dy;
        if (yy < 0 || yy >= map.rows) continue;
        const float* row = map.ptr<float>(yy);
        for (int dx = -1; dx <= 1; ++dx) {
            const int xx = x + dx;
            if ((dx || dy) && xx >= 0 && xx < map.cols && row[xx] > v) return false;
        }
    }
    return true;
}

// m̄: mean of the local maxima at or above `threshold`, the global maximum excluded.
float mean_of_other_local_maxima(const cv::Mat& map, float threshold) {
    double sum = 0;
    float largest = 0;
    int count = 0;
    for (int y = 0; y < map.rows; ++y) {
        const float* row = map.ptr<float>(y);
        for (int x = 0; x < map.cols; ++x) {
            if (row[x] < threshold || !is_local_max(map, x, y)) continue;
            sum += row[x];
            largest = std::max(largest, row[x]);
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
    const float m_bar = mean_of_other_local_maxima(dst, config.local_max_threshold * config.M);
    dst *= (config.M - m_bar) * (config.M - m_bar);
}

}  // namespace saccade::cpu
