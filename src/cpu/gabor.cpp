// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <vector>

#include <opencv2/imgproc.hpp>

#include "cpu/gabor_separable.hpp"
#include "cpu/passes.hpp"

namespace saccade::cpu {

namespace {

// Per worker thread, kept from frame to frame (grown to the largest level seen): the separable
// form's row-filtered planes.
thread_local std::vector<float> row_filtered;

}  // namespace

void gabor(const cv::Mat& intensity, const model::GaborKernels& kernels, int theta, cv::Mat& energy, cv::Mat& scratch) {
    // Correlation (no kernel flip), reflect-101 borders: the shader does the same. The separable
    // form takes about a third of the multiplications of the 9×9 kernels.
    const int radius = kernels.even[theta].rows / 2;
    const bool separable = static_cast<int>(kernels.separable.size()) > theta && intensity.type() == CV_32F &&
                           static_cast<int>(kernels.envelope.size()) == radius + 1;
    if (!separable || !gabor_separable(intensity, kernels.separable[theta], kernels.envelope, radius, energy, scratch, row_filtered)) {
        // larger kernels (up to 31×31), or kernels without the separable form
        cv::filter2D(intensity, energy, CV_32F, kernels.even[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
        cv::filter2D(intensity, scratch, CV_32F, kernels.odd[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
    }
    cv::magnitude(energy, scratch, energy);
}

}  // namespace saccade::cpu
