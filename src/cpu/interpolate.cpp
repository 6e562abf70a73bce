#include <algorithm>
#include <cmath>

#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// Where pixel i of the destination level lies in source pixels, and its two neighbours with the
// weight of the second, the border replicated. pyr_down keeps the even samples, so pixel i of
// level l sits at pixel i·2^l of the frame: no half-pixel offset.
struct Tap {
    int i0, i1;
    float w1;
};

Tap tap(int i, float scale, int source_size) {
    const float s = std::min(static_cast<float>(i) * scale, static_cast<float>(source_size - 1));
    const int i0 = static_cast<int>(s);
    return {i0, std::min(i0 + 1, source_size - 1), s - static_cast<float>(i0)};
}

}  // namespace

void interpolate_level(const cv::Mat& src, int levels_up, cv::Size size, cv::Mat& dst) {
    CV_Assert(src.depth() == CV_32F);
    dst.create(size, src.type());
    const int cn = src.channels();
    const float scale = std::ldexp(1.0f, -levels_up);  // source pixels per destination pixel
    for (int y = 0; y < size.height; ++y) {
        const Tap ty = tap(y, scale, src.rows);
        const float* row0 = src.ptr<float>(ty.i0);
        const float* row1 = src.ptr<float>(ty.i1);
        float* out = dst.ptr<float>(y);
        for (int x = 0; x < size.width; ++x) {
            const Tap tx = tap(x, scale, src.cols);
            for (int c = 0; c < cn; ++c) {
                const float top = row0[tx.i0 * cn + c] + tx.w1 * (row0[tx.i1 * cn + c] - row0[tx.i0 * cn + c]);
                const float bottom = row1[tx.i0 * cn + c] + tx.w1 * (row1[tx.i1 * cn + c] - row1[tx.i0 * cn + c]);
                out[x * cn + c] = top + ty.w1 * (bottom - top);
            }
        }
    }
}

}  // namespace saccade::cpu
