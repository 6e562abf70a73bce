#include "cpu/passes.hpp"

#include <algorithm>

#include <opencv2/core/utility.hpp>

namespace saccade::cpu {

void channels(const cv::Mat& bgr, const ChannelsConfig& config, cv::Mat& irgby) {
    CV_Assert(bgr.type() == CV_8UC3);
    irgby.create(bgr.size(), CV_32FC3);
    // max(I) first: the hue threshold is relative to the brightest pixel of the frame.
    int max_sum = 0;
    for (int y = 0; y < bgr.rows; ++y) {
        const uchar* row = bgr.ptr<uchar>(y);
        for (int x = 0; x < 3 * bgr.cols; x += 3) max_sum = std::max(max_sum, row[x] + row[x + 1] + row[x + 2]);
    }
    const float threshold = config.intensity_threshold * static_cast<float>(max_sum) / (3.0f * 255.0f);
    cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& rows) {
        constexpr float scale = 1.0f / 255.0f;
        for (int y = rows.start; y < rows.end; ++y) {
            const uchar* in = bgr.ptr<uchar>(y);
            float* out = irgby.ptr<float>(y);
            // Branch-free, so that the compiler vectorises it: where I is under the threshold the
            // normalised r, g, b are 0 and with them R, G, B, Y.
            for (int x = 0; x < 3 * bgr.cols; x += 3) {
                const float b = in[x] * scale, g = in[x + 1] * scale, r = in[x + 2] * scale;
                const float I = (r + g + b) * (1.0f / 3.0f);
                const float inv = (I > threshold ? 1.0f : 0.0f) / std::max(I, 1e-30f);
                const float rn = r * inv, gn = g * inv, bn = b * inv;
                const float R = std::max(0.0f, rn - (gn + bn) * 0.5f);
                const float G = std::max(0.0f, gn - (rn + bn) * 0.5f);
                const float B = std::max(0.0f, bn - (rn + gn) * 0.5f);
                const float Y = std::max(0.0f, (rn + gn) * 0.5f - std::abs(rn - gn) * 0.5f - bn);
                out[x] = I;
                out[x + 1] = R - G;
                out[x + 2] = B - Y;
            }
        }
    });
}

}  // namespace saccade::cpu
