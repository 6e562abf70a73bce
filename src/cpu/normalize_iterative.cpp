// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The iterative N(·) of Itti & Koch (2001, J. Electronic Imaging 10(1)), as the iLab
// Neuromorphic Vision Toolkit (maxNormalizeFancy) implements it: the map scaled to [0, ceiling], then
// `iterations` times M ← max(M + c_ex²·G_ex ∗ M − c_inh²·G_inh ∗ M − C_inh·max(M), 0). The
// Gaussians are separable, their reach at most half the map's shorter side, and renormalised at
// the borders to the part of the kernel inside the map (the toolkit's CONV_BOUNDARY_CLEAN), so
// that a border has no more and no less surround than it has. shaders/normalize_iterative.comp
// computes the same sums in the same order.
#include <algorithm>
#include <cmath>
#include <vector>

#include "cpu/passes.hpp"
#include "model/map_kernels.hpp"

namespace saccade::cpu {

namespace {

// Σ g·v over the taps of `kernel` that fall inside 0 … n − 1, over Σ g of those taps: v(i) is
// the value at position i (a row's or a column's).
template <class Value>
float clean_filter(const std::vector<float>& kernel, int at, int n, const Value& v) {
    const int reach = static_cast<int>(kernel.size()) - 1;
    float sum = 0, weight = 0;
    for (int j = -reach; j <= reach; ++j) {
        const int i = at + j;
        if (i < 0 || i >= n) continue;
        const float g = kernel[std::abs(j)];
        sum += g * v(i);
        weight += g;
    }
    return sum / weight;
}

}  // namespace

void normalize_iterative(cv::Mat& map, const NormalizeConfig& config) {
    CV_Assert(map.type() == CV_32F && map.isContinuous());
    double lo = 0, hi = 0;
    cv::minMaxLoc(map, &lo, &hi);
    if (!(hi > lo) || hi - lo < config.flat_range) {
        map.setTo(0);
        return;
    }
    const int w = map.cols, h = map.rows;
    float* m = map.ptr<float>();
    const float low = static_cast<float>(lo), scale = static_cast<float>(config.ceiling / (hi - lo));
    for (int i = 0; i < w * h; ++i) m[i] = (m[i] - low) * scale;
    // Per thread, made again only when the map's size or the σ change: no allocation per frame.
    thread_local struct {
        cv::Size size;
        float sigma_ex = -1, sigma_inh = -1;
        std::vector<float> excitation, inhibition;
    } kernels;
    if (kernels.size != map.size() || kernels.sigma_ex != config.sigma_ex || kernels.sigma_inh != config.sigma_inh)
        kernels = {map.size(), config.sigma_ex, config.sigma_inh, model::iterative_kernel(map.size(), config.sigma_ex),
                   model::iterative_kernel(map.size(), config.sigma_inh)};
    const std::vector<float>& excitation = kernels.excitation;
    const std::vector<float>& inhibition = kernels.inhibition;
    const float c_ex = config.c_ex * config.c_ex, c_inh = config.c_inh * config.c_inh;
    thread_local std::vector<float> rows_ex, rows_inh;  // the map filtered along x
    rows_ex.resize(static_cast<std::size_t>(w) * h);
    rows_inh.resize(rows_ex.size());
    for (int iteration = 0; iteration < config.iterations; ++iteration) {
        const float inhibition_of_all = config.C_inh * *std::max_element(m, m + w * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const auto row = [&](int i) { return m[y * w + i]; };
                rows_ex[y * w + x] = clean_filter(excitation, x, w, row);
                rows_inh[y * w + x] = clean_filter(inhibition, x, w, row);
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float ex = clean_filter(excitation, y, h, [&](int i) { return rows_ex[i * w + x]; });
                const float inh = clean_filter(inhibition, y, h, [&](int i) { return rows_inh[i * w + x]; });
                const float v = m[y * w + x] + c_ex * ex - c_inh * inh - inhibition_of_all;
                m[y * w + x] = std::max(v, 0.0f);
            }
    }
}

}  // namespace saccade::cpu
