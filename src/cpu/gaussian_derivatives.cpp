// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/fovea_passes.hpp"

#include <opencv2/imgproc.hpp>

namespace saccade::cpu {

void gaussian_derivative(const cv::Mat& level, const model::DerivativeKernels& kernels, int order, Axis d, cv::Mat& out) {
    const cv::Mat along(kernels.taps[order]), across(kernels.taps[0]);
    const bool x = d == Axis::x;
    // sepFilter2D correlates (no flip), filtering the rows first: the shader's order. A level is a
    // row range of the fovea stack: BORDER_ISOLATED keeps the neighbouring levels out of its border.
    cv::sepFilter2D(level, out, CV_32F, x ? along : across, x ? across : along, cv::Point(-1, -1), 0,
                    cv::BORDER_REFLECT_101 | cv::BORDER_ISOLATED);
}

namespace {

// (G_x^(k) * src)² + (G_y^(k) * src)² of one level into `out`.
void magnitude(const cv::Mat& src, const model::DerivativeKernels& kernels, int order, cv::Mat out, std::array<cv::Mat, 2>& scratch) {
    gaussian_derivative(src, kernels, order, Axis::x, scratch[0]);
    gaussian_derivative(src, kernels, order, Axis::y, scratch[1]);
    for (int y = 0; y < out.rows; ++y)
        for (int x = 0; x < out.cols; ++x) {
            const float gx = scratch[0].at<float>(y, x), gy = scratch[1].at<float>(y, x);
            out.at<float>(y, x) = gx * gx + gy * gy;
        }
}

}  // namespace

void magnitudes(const cv::Mat& stack, int size, const model::DerivativeKernels& kernels, int order, cv::Mat& out, std::array<cv::Mat, 2>& scratch) {
    out.create(stack.size(), CV_32F);
    for (int k = 0; k < stack.rows / size; ++k) {
        const cv::Range rows(k * size, (k + 1) * size);
        magnitude(stack.rowRange(rows), kernels, order, out.rowRange(rows), scratch);
    }
}

void gaussian_derivatives(const cv::Mat& F, const cv::Mat& difference, int size, const model::DerivativeKernels& kernels, DerivativeMaps& out,
                          std::array<cv::Mat, 2>& scratch) {
    magnitudes(F, size, kernels, 0, out.I0, scratch);
    magnitudes(F, size, kernels, 1, out.I1, scratch);
    magnitudes(F, size, kernels, 2, out.I2, scratch);
    magnitudes(difference, size, kernels, 1, out.M, scratch);
}

}  // namespace saccade::cpu
