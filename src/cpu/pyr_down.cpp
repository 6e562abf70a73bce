#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// Output pixel (x, y) of the [1 4 6 4 1]/16 blur and decimation, from source pixels 2x − 2 …
// 2x + 2 and 2y − 2 … 2y + 2, reflect-101: the row sums first, then the column (cv::pyrDown's
// order). For the one pixel more than half the source that cv::pyrDown fills otherwise.
void pyr_down_pixel(const cv::Mat& src, int x, int y, cv::Mat& dst) {
    const int cn = src.channels();
    const auto taps = [](float v0, float v1, float v2, float v3, float v4) { return v2 * 6.0f + (v1 + v3) * 4.0f + v0 + v4; };
    for (int c = 0; c < cn; ++c) {
        float rows[5];
        for (int k = 0; k < 5; ++k) {
            const float* row = src.ptr<float>(cv::borderInterpolate(2 * y - 2 + k, src.rows, cv::BORDER_REFLECT_101));
            const auto at = [&](int i) { return row[cv::borderInterpolate(2 * x + i, src.cols, cv::BORDER_REFLECT_101) * cn + c]; };
            rows[k] = taps(at(-2), at(-1), at(0), at(1), at(2));
        }
        dst.ptr<float>(y)[x * cn + c] = taps(rows[0], rows[1], rows[2], rows[3], rows[4]) * (1.0f / 256.0f);
    }
}

}  // namespace

void pyr_down(const cv::Mat& src, cv::Size size, cv::Mat& dst) {
    // cv::pyrDown is exactly the [1 4 6 4 1]/16 separable kernel with reflect-101 borders, at the
    // even samples, except for an output pixel past half an even source (the pyramid's levels
    // cover the frame: feature_maps.hpp), which it does not reflect: that column and row again.
    cv::pyrDown(src, dst, size, cv::BORDER_REFLECT_101);
    if (2 * size.width > src.cols + 1)
        for (int y = 0; y < size.height; ++y) pyr_down_pixel(src, size.width - 1, y, dst);
    if (2 * size.height > src.rows + 1)
        for (int x = 0; x < size.width; ++x) pyr_down_pixel(src, x, size.height - 1, dst);
}

}  // namespace saccade::cpu
