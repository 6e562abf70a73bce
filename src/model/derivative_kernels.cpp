// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "model/derivative_kernels.hpp"

#include <cmath>
#include <numeric>

namespace saccade::model {

DerivativeKernels make_derivative_kernels(const GoncalvesConfig& config) {
    DerivativeKernels kernels;
    const int r = kernels.radius = config.radius();
    const double s2 = static_cast<double>(config.sigma) * config.sigma;
    std::vector<double> g, g1, g2;
    for (int t = -r; t <= r; ++t) {
        g.push_back(std::exp(-0.5 * t * t / s2));
        g1.push_back(t * g.back());
        g2.push_back(t * t * g.back());
    }
    const double sum = std::accumulate(g.begin(), g.end(), 0.0);
    double moment1 = 0, moment2 = 0;
    for (int i = 0; i <= 2 * r; ++i) moment1 += (i - r) * g1[i];
    // k2 ∝ (t² − m)·g with m = Σt²g/Σg (so Σ k2 = 0), then scaled to Σ t²·k2 = 2.
    const double m = std::accumulate(g2.begin(), g2.end(), 0.0) / sum;
    for (int i = 0; i <= 2 * r; ++i) g2[i] -= m * g[i];
    for (int i = 0; i <= 2 * r; ++i) moment2 += (i - r) * (i - r) * g2[i];
    for (int i = 0; i <= 2 * r; ++i) {
        kernels.taps[0].push_back(static_cast<float>(g[i] / sum));
        kernels.taps[1].push_back(static_cast<float>(g1[i] / moment1));
        kernels.taps[2].push_back(static_cast<float>(2.0 * g2[i] / moment2));
    }
    return kernels;
}

}  // namespace saccade::model
