// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "frame_surround.hpp"

#include <array>
#include <cmath>
#include <cstring>

#include <opencv2/core/utility.hpp>

namespace saccade {

namespace {

// small(i, j) = the mean of the frame's pixels in the block [i·step, (i + 1)·step) × [j·step,
// (j + 1)·step) (cut at the frame's edge), for the blocks in `blocks` (of small's grid): each
// block row's frame rows summed column by column first, then the columns of each block.
void block_means(const cv::Mat& bgr, int step, cv::Rect blocks, cv::Mat& small, std::vector<int>& sums) {
    const int x0 = blocks.x * step, x1 = std::min(bgr.cols, (blocks.x + blocks.width) * step);
    sums.resize(static_cast<std::size_t>(3 * (x1 - x0)));
    for (int j = blocks.y; j < blocks.y + blocks.height; ++j) {
        const int y0 = j * step, y1 = std::min(bgr.rows, y0 + step);
        std::fill(sums.begin(), sums.end(), 0);
        for (int y = y0; y < y1; ++y) {
            const uchar* row = bgr.ptr<uchar>(y) + 3 * x0;
            for (int k = 0; k < 3 * (x1 - x0); ++k) sums[k] += row[k];
        }
        for (int i = blocks.x; i < blocks.x + blocks.width; ++i) {
            const int b0 = i * step - x0, b1 = std::min(x1, (i + 1) * step) - x0;
            int total[3] = {0, 0, 0};
            for (int x = b0; x < b1; ++x)
                for (int c = 0; c < 3; ++c) total[c] += sums[3 * x + c];
            const int count = (b1 - b0) * (y1 - y0);
            cv::Vec3b& out = small.at<cv::Vec3b>(j, i);
            for (int c = 0; c < 3; ++c) out[c] = static_cast<uchar>((total[c] + count / 2) / count);
        }
    }
}

}  // namespace

// Padded pixel X is frame pixel X − P, mirrored into the frame (reflect-101), at the small
// image's resolution: pixel i of it covers frame pixels i·step … (i + 1)·step − 1, so frame
// pixel x lies at (x + ½)/step − ½ of it, the nearest small pixel where that is outside.
FrameSurround::Tap FrameSurround::tap(int padded, int P, int frame_side, int small_side, int step) {
    const int x = cv::borderInterpolate(padded - P, frame_side, cv::BORDER_REFLECT_101);
    const float u = std::clamp((static_cast<float>(x) + 0.5f) / static_cast<float>(step) - 0.5f, 0.0f,
                               static_cast<float>(small_side - 1));
    const int i0 = static_cast<int>(u);
    return {i0, std::min(i0 + 1, small_side - 1), u - static_cast<float>(i0)};
}

void FrameSurround::prepare(cv::Size frame, int level) {
    frame_ = frame;
    level_ = level;
    const int P = surround_width(level), step = 1 << level;
    padded_.create(frame.height + 2 * P, frame.width + 2 * P, CV_8UC3);
    small_.create((frame.height + step - 1) / step, (frame.width + step - 1) / step, CV_8UC3);
    columns_.clear();
    rows_.clear();
    for (int X = 0; X < padded_.cols; ++X) columns_.push_back(tap(X, P, frame.width, small_.cols, step));
    for (int Y = 0; Y < padded_.rows; ++Y) rows_.push_back(tap(Y, P, frame.height, small_.rows, step));
    across_.create(small_.rows, padded_.cols, CV_32FC3);
}

const cv::Mat& FrameSurround::make(const cv::Mat& bgr, int level) {
    CV_Assert(bgr.type() == CV_8UC3);
    if (bgr.size() != frame_ || level != level_) prepare(bgr.size(), level);
    const int P = surround_width(level), step = 1 << level;
    // The surround mirrors the frame's pixels up to P from its borders: it reads the small image's
    // blocks up to P / step + 1 from each border, and only those are made.
    // Four bands that do not overlap, one job each: the top and bottom rows, then the left and
    // right columns of the rows between.
    const int depth = std::min({P / step + 2, small_.cols, small_.rows});
    const int bottom = std::max(depth, small_.rows - depth), right = std::max(depth, small_.cols - depth);
    const std::array<cv::Rect, 4> bands{cv::Rect(0, 0, small_.cols, depth), cv::Rect(0, bottom, small_.cols, small_.rows - bottom),
                                        cv::Rect(0, depth, depth, bottom - depth),
                                        cv::Rect(right, depth, small_.cols - right, bottom - depth)};
    cv::parallel_for_(cv::Range(0, static_cast<int>(bands.size())), [&](const cv::Range& jobs) {
        for (int band = jobs.start; band < jobs.end; ++band)
            if (!bands[band].empty()) block_means(bgr, step, bands[band], small_, sums_[band]);
    });
    // Bilinear: the small image along x at the padded columns the surround reads (every column of
    // the bands' rows, the left and right strips' columns of the others), then along y at each
    // padded pixel of the surround.
    const auto across = [&](int j, int X0, int X1) {
        const cv::Vec3b* in = small_.ptr<cv::Vec3b>(j);
        cv::Vec3f* out = across_.ptr<cv::Vec3f>(j);
        for (int X = X0; X < X1; ++X) {
            const Tap t = columns_[X];
            out[X] = cv::Vec3f(in[t.i0]) + t.w1 * (cv::Vec3f(in[t.i1]) - cv::Vec3f(in[t.i0]));
        }
    };
    for (int j = 0; j < small_.rows; ++j) {
        if (j < depth || j >= small_.rows - depth) {
            across(j, 0, padded_.cols);
        } else {
            across(j, 0, P);
            across(j, P + bgr.cols, padded_.cols);
        }
    }
    const auto fill = [&](int Y, int X0, int X1) {
        const Tap t = rows_[Y];
        const cv::Vec3f* a = across_.ptr<cv::Vec3f>(t.i0);
        const cv::Vec3f* b = across_.ptr<cv::Vec3f>(t.i1);
        cv::Vec3b* out = padded_.ptr<cv::Vec3b>(Y);
        for (int X = X0; X < X1; ++X) {
            const cv::Vec3f v = a[X] + t.w1 * (b[X] - a[X]);
            out[X] = cv::Vec3b(cv::saturate_cast<uchar>(v[0]), cv::saturate_cast<uchar>(v[1]), cv::saturate_cast<uchar>(v[2]));
        }
    };
    // Row by row in parallel, the frame's own pixels copied in between.
    cv::parallel_for_(cv::Range(0, padded_.rows), [&](const cv::Range& rows) {
        for (int Y = rows.start; Y < rows.end; ++Y) {
            if (Y < P || Y >= P + bgr.rows) {
                fill(Y, 0, padded_.cols);
                continue;
            }
            std::memcpy(padded_.ptr<uchar>(Y) + 3 * P, bgr.ptr<uchar>(Y - P), 3 * static_cast<std::size_t>(bgr.cols));
            fill(Y, 0, P);
            fill(Y, P + bgr.cols, padded_.cols);
        }
    });
    return padded_;
}

}  // namespace saccade
