// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

float taps_1_4_6_4_1(float v0, float v1, float v2, float v3, float v4) { return v2 * 6.0f + (v1 + v3) * 4.0f + v0 + v4; }

// Output pixels (x, y) for x in xs, y in ys of the [1 4 6 4 1]/16 blur and decimation, from
// source pixels 2x − 2 … 2x + 2 and 2y − 2 … 2y + 2, reflect-101: the row sums first, then the
// column (cv::pyrDown's order). For the one column or row more than half an even source, which
// cv::pyrDown fills otherwise.
void pyr_down_pixels(const cv::Mat& src, cv::Range xs, cv::Range ys, cv::Mat& dst) {
    const int cn = src.channels();
    for (int y = ys.start; y < ys.end; ++y) {
        const float* rows[5];
        for (int k = 0; k < 5; ++k) rows[k] = src.ptr<float>(cv::borderInterpolate(2 * y - 2 + k, src.rows, cv::BORDER_REFLECT_101));
        for (int x = xs.start; x < xs.end; ++x) {
            int columns[5];
            for (int k = 0; k < 5; ++k) columns[k] = cv::borderInterpolate(2 * x - 2 + k, src.cols, cv::BORDER_REFLECT_101) * cn;
            for (int c = 0; c < cn; ++c) {
                float sums[5];
                for (int k = 0; k < 5; ++k) {
                    const float* row = rows[k] + c;
                    sums[k] = taps_1_4_6_4_1(row[columns[0]], row[columns[1]], row[columns[2]], row[columns[3]], row[columns[4]]);
                }
                dst.ptr<float>(y)[x * cn + c] = taps_1_4_6_4_1(sums[0], sums[1], sums[2], sums[3], sums[4]) * (1.0f / 256.0f);
            }
        }
    }
}

}  // namespace

void pyr_down(const cv::Mat& src, cv::Size size, cv::Mat& dst) {
    // cv::pyrDown is exactly the [1 4 6 4 1]/16 separable kernel with reflect-101 borders, at the
    // even samples, except for an output pixel past half an even source (the pyramid's levels
    // cover the frame: model/feature_maps.hpp), which it does not reflect: that column and row again.
    cv::pyrDown(src, dst, size, cv::BORDER_REFLECT_101);
    if (2 * size.width > src.cols + 1) pyr_down_pixels(src, {size.width - 1, size.width}, {0, size.height}, dst);
    if (2 * size.height > src.rows + 1) pyr_down_pixels(src, {0, size.width}, {size.height - 1, size.height}, dst);
}

}  // namespace saccade::cpu
