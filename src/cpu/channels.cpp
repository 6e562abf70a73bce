#include "cpu/passes.hpp"

#include <algorithm>

#include <opencv2/core/utility.hpp>

namespace saccade::cpu {

namespace {

// Itti et al.'s broadly tuned colour channels, negatives set to 0, then the opponency planes.
cv::Vec3f intensity_and_opponency(float b, float g, float r, float I, float threshold) {
    if (I <= threshold) return {I, 0.0f, 0.0f};
    const float inv = 1.0f / I;
    r *= inv, g *= inv, b *= inv;
    const float R = std::max(0.0f, r - (g + b) * 0.5f);
    const float G = std::max(0.0f, g - (r + b) * 0.5f);
    const float B = std::max(0.0f, b - (r + g) * 0.5f);
    const float Y = std::max(0.0f, (r + g) * 0.5f - std::abs(r - g) * 0.5f - b);
    return {I, R - G, B - Y};
}

}  // namespace

void channels(const cv::Mat& bgr, const ChannelsConfig& config, cv::Mat& irgby) {
    CV_Assert(bgr.type() == CV_8UC3);
    irgby.create(bgr.size(), CV_32FC3);
    // max(I) first: the hue threshold is relative to the brightest pixel of the frame.
    int max_sum = 0;
    for (int y = 0; y < bgr.rows; ++y) {
        const auto* row = bgr.ptr<cv::Vec3b>(y);
        for (int x = 0; x < bgr.cols; ++x) max_sum = std::max(max_sum, row[x][0] + row[x][1] + row[x][2]);
    }
    const float threshold = config.intensity_threshold * static_cast<float>(max_sum) / (3.0f * 255.0f);
    cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& rows) {
        constexpr float scale = 1.0f / 255.0f;
        for (int y = rows.start; y < rows.end; ++y) {
            const auto* in = bgr.ptr<cv::Vec3b>(y);
            auto* out = irgby.ptr<cv::Vec3f>(y);
            for (int x = 0; x < bgr.cols; ++x) {
                const float b = in[x][0] * scale, g = in[x][1] * scale, r = in[x][2] * scale;
                out[x] = intensity_and_opponency(b, g, r, (r + g + b) * (1.0f / 3.0f), threshold);
            }
        }
    });
}

}  // namespace saccade::cpu
