// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <cmath>

#include <opencv2/core/base.hpp>

#include "cpu/passes.hpp"
#include "model/map_kernels.hpp"

namespace saccade::cpu {

namespace {

// Separable, rows first, reflect-101 (repeated where the kernel is wider than the map), the taps
// summed from −reach to reach: the order of shaders/saliency.comp.
void blur(cv::Mat& S, const std::vector<float>& kernel, cv::Mat& scratch) {
    const int reach = static_cast<int>(kernel.size()) - 1;
    const int w = S.cols, h = S.rows;
    scratch.create(S.size(), CV_32F);
    // Where each tap of each position lands: made per call (the map is small), not per tap.
    thread_local std::vector<int> at;
    const auto fill = [&](int n) {
        at.resize(static_cast<std::size_t>(n) * (2 * reach + 1));
        for (int i = 0; i < n; ++i)
            for (int j = -reach; j <= reach; ++j) at[i * (2 * reach + 1) + j + reach] = cv::borderInterpolate(i + j, n, cv::BORDER_REFLECT_101);
    };
    fill(w);
    for (int y = 0; y < h; ++y) {
        const float* row = S.ptr<float>(y);
        float* out = scratch.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
            const int* taps = &at[x * (2 * reach + 1)];
            float sum = 0;
            for (int j = -reach; j <= reach; ++j) sum += kernel[std::abs(j)] * row[taps[j + reach]];
            out[x] = sum;
        }
    }
    fill(h);
    for (int y = 0; y < h; ++y) {
        const int* taps = &at[y * (2 * reach + 1)];
        float* out = S.ptr<float>(y);
        for (int x = 0; x < w; ++x) {
            float sum = 0;
            for (int j = -reach; j <= reach; ++j) sum += kernel[std::abs(j)] * scratch.ptr<float>(taps[j + reach])[x];
            out[x] = sum;
        }
    }
}

}  // namespace

void saliency(const std::array<cv::Mat, 3>& conspicuity, const WeightsConfig& weights, const NormalizeConfig& config,
              float blur_fraction, cv::Mat& S, cv::Mat& scratch) {
    const std::array<float, 3> w{weights.intensity, weights.color, weights.orientation};
    const float total = w[0] + w[1] + w[2];
    S.create(conspicuity[0].size(), CV_32F);
    S.setTo(0);
    for (int f = 0; f < 3; ++f) {
        if (w[f] == 0) continue;
        normalize(conspicuity[f], conspicuity[f], config, scratch);
        cv::scaleAdd(scratch, w[f] / total, S, S);
    }
    // Made again only when the map's size or the blur change: no allocation per frame.
    thread_local struct {
        cv::Size size;
        float blur = -1;
        std::vector<float> taps;
    } kernel;
    if (kernel.size != S.size() || kernel.blur != blur_fraction) kernel = {S.size(), blur_fraction, model::saliency_blur_kernel(S.size(), blur_fraction)};
    if (!kernel.taps.empty()) blur(S, kernel.taps, scratch);
}

}  // namespace saccade::cpu
