// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "model/map_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace saccade::model {

std::vector<float> gaussian_taps(double sigma, int reach) {
    std::vector<double> taps(reach + 1);
    double total = 0;
    for (int j = 0; j <= reach; ++j) {
        taps[j] = std::exp(-j * j / (2 * sigma * sigma));
        total += j == 0 ? taps[j] : 2 * taps[j];
    }
    std::vector<float> kernel;
    for (const double t : taps) kernel.push_back(static_cast<float>(t / total));
    return kernel;
}

std::vector<float> saliency_blur_kernel(cv::Size map_size, float blur) {
    const double sigma = static_cast<double>(blur) * map_size.width;
    if (!(sigma > 0)) return {};
    return gaussian_taps(sigma, static_cast<int>(std::ceil(3 * sigma)));
}

std::vector<float> iterative_kernel(cv::Size size, float fraction) {
    const double sigma = static_cast<double>(fraction) * std::max(size.width, size.height);
    return gaussian_taps(sigma, std::min(static_cast<int>(std::ceil(3 * sigma)), std::max(0, std::min(size.width, size.height) / 2 - 1)));
}

}  // namespace saccade::model
