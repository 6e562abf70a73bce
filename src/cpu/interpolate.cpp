// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cmath>
#include <vector>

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

// Per worker thread, kept from frame to frame (they only grow, to the largest level seen): the
// column taps, and source rows already interpolated along x.
struct RowCache {
    std::vector<Tap> columns;
    std::vector<float> rows[2];
    int row_of[2] = {-1, -1};  // the source row each buffer holds
};

// Source row `y` interpolated along x: the `top` (or `bottom`) of the bilinear formula.
template <int CN>
void interpolate_row(const float* row, const Tap* columns, int width, int cn, float* out) {
    if constexpr (CN > 0) cn = CN;
    for (int x = 0; x < width; ++x) {
        const Tap t = columns[x];
        const float* a = row + t.i0 * cn;
        const float* b = row + t.i1 * cn;
        for (int c = 0; c < cn; ++c) out[x * cn + c] = a[c] + t.w1 * (b[c] - a[c]);
    }
}

template <int CN>
void interpolate(const cv::Mat& src, float scale, cv::Size size, cv::Mat& dst) {
    thread_local RowCache cache;
    const int cn = src.channels();
    const int n = size.width * cn;
    cache.columns.resize(size.width);
    for (int x = 0; x < size.width; ++x) cache.columns[x] = tap(x, scale, src.cols);
    for (auto& row : cache.rows) row.resize(n);
    cache.row_of[0] = cache.row_of[1] = -1;
    // Horizontal first, once per source row, then vertical: top + w·(bottom − top) with top and
    // bottom the rows along x, the same arithmetic as pixel by pixel.
    auto row = [&](int y) -> const float* {
        for (int k = 0; k < 2; ++k)
            if (cache.row_of[k] == y) return cache.rows[k].data();
        // Replace the buffer that holds the lower row: y only grows.
        const int k = cache.row_of[0] < cache.row_of[1] ? 0 : 1;
        interpolate_row<CN>(src.ptr<float>(y), cache.columns.data(), size.width, cn, cache.rows[k].data());
        cache.row_of[k] = y;
        return cache.rows[k].data();
    };
    for (int y = 0; y < size.height; ++y) {
        const Tap ty = tap(y, scale, src.rows);
        const float* top = row(ty.i0);
        const float* bottom = row(ty.i1);
        float* out = dst.ptr<float>(y);
        const float w = ty.w1;
        for (int i = 0; i < n; ++i) out[i] = top[i] + w * (bottom[i] - top[i]);
    }
}

}  // namespace

void interpolate_level(const cv::Mat& src, int levels_up, cv::Size size, cv::Mat& dst) {
    CV_Assert(src.depth() == CV_32F);
    dst.create(size, src.type());
    const float scale = std::ldexp(1.0f, -levels_up);  // source pixels per destination pixel
    switch (src.channels()) {
        case 1: interpolate<1>(src, scale, size, dst); break;
        case 3: interpolate<3>(src, scale, size, dst); break;
        default: interpolate<0>(src, scale, size, dst); break;
    }
}

}  // namespace saccade::cpu
