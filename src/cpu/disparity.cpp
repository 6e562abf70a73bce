// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <algorithm>
#include <cstdlib>
#include <limits>

#include "cpu/fovea_passes.hpp"
#include "saccade/fovea.hpp"

namespace saccade::cpu {

namespace {

// The shifts a cell tries, lo … hi, and the one it keeps where none can be compared or where
// costs tie (the nearest to it wins): on level 0 0 … R with 0 predicted; on level k the coarser
// estimate q, which is q·W_{k−1}/W_k cells here (rounded), ± the width of a coarser cell, within
// the R·W_0 pixels of level 0: 0 … ⌊R·W_0/W_k⌋. All integers, as in shaders/disparity.comp.
struct Candidates {
    int predicted = 0, lo = 0, hi = 0;
};

Candidates candidates(const std::vector<cv::Rect>& windows, int size, int range, int level, cv::Point cell, const cv::Mat& shift) {
    if (level == 0) return {0, 0, range};
    const int W = windows[level].width, coarser = windows[level - 1].width;
    const int cap = range * windows[0].width / W;
    const cv::Point parent = cell_holding(windows, size, level, cell, level - 1);
    const int q = shift.at<int>((level - 1) * size + parent.y, parent.x);
    const int predicted = std::min((2 * q * coarser + W) / (2 * W), cap);
    const int rho = (coarser + W - 1) / W;
    return {predicted, std::max(0, predicted - rho), std::min(cap, predicted + rho)};
}

}  // namespace

void disparity(const cv::Mat& I2, const cv::Mat& I2_right, const std::vector<cv::Rect>& windows, const GoncalvesConfig& config,
               cv::Mat& shift, cv::Mat& D) {
    const int n = config.size, r = config.disparity_patch, range = config.disparity_range;
    shift.create(I2.size(), CV_32S);
    D.create(I2.size(), CV_32F);
    for (int k = 0; k < static_cast<int>(windows.size()); ++k) {
        const int top = k * n;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const Candidates c = candidates(windows, n, range, k, {i, j}, shift);
                // The patch, clipped to the level. A candidate counts only where its shifted patch
                // lies inside the level (s <= x0); where not even the predicted shift does, the
                // match is beyond the window and the cell keeps the prediction.
                const int x0 = std::max(0, i - r), x1 = std::min(n - 1, i + r);
                const int y0 = std::max(0, j - r), y1 = std::min(n - 1, j + r);
                int d = c.predicted;
                if (c.predicted <= x0) {
                    float best = std::numeric_limits<float>::infinity();
                    for (int s = c.lo; s <= std::min(c.hi, x0); ++s) {
                        float cost = 0;  // summed row by row, column by column, as the shader does
                        for (int y = top + y0; y <= top + y1; ++y)
                            for (int x = x0; x <= x1; ++x) {
                                const float e = I2.at<float>(y, x) - I2_right.at<float>(y, x - s);
                                cost += e * e;
                            }
                        if (cost < best || (cost == best && std::abs(s - c.predicted) < std::abs(d - c.predicted))) {
                            best = cost;
                            d = s;
                        }
                    }
                }
                shift.at<int>(top + j, i) = d;
                D.at<float>(top + j, i) =
                    static_cast<float>(d * windows[k].width) / static_cast<float>(range * windows[0].width);
            }
    }
}

}  // namespace saccade::cpu
