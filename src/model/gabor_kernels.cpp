// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "model/gabor_kernels.hpp"

#include <cmath>
#include <numbers>

namespace saccade::model {

GaborKernels make_gabor_kernels(const GaborConfig& config) {
    GaborKernels kernels;
    const int half = config.size / 2;
    const double k = 2.0 * std::numbers::pi / config.wavelength;
    auto gauss = [&](int x) { return std::exp(-(x * x) / (2.0 * config.sigma * config.sigma)); };
    for (int j = 0; j <= half; ++j) kernels.envelope.push_back(static_cast<float>(gauss(j)));
    for (int i = 0; i < config.orientations; ++i) {
        const double theta = std::numbers::pi * i / config.orientations;
        cv::Mat envelope(config.size, config.size, CV_64F), even(envelope.size(), CV_64F), odd(envelope.size(), CV_64F);
        for (int y = -half; y <= half; ++y)
            for (int x = -half; x <= half; ++x) {
                const double g = std::exp(-(x * x + y * y) / (2.0 * config.sigma * config.sigma));
                const double phase = k * (x * std::cos(theta) + y * std::sin(theta));
                envelope.at<double>(y + half, x + half) = g;
                even.at<double>(y + half, x + half) = g * std::cos(phase);
                odd.at<double>(y + half, x + half) = g * std::sin(phase);
            }
        // The even kernel loses its DC response so that uniform regions have no orientation energy.
        const double envelope_sum = cv::sum(envelope)[0];
        const double dc = cv::sum(even)[0] / envelope_sum;
        even -= envelope * dc;
        kernels.even.emplace_back();
        kernels.odd.emplace_back();
        even.convertTo(kernels.even.back(), CV_32F, 1.0 / envelope_sum);
        odd.convertTo(kernels.odd.back(), CV_32F, 1.0 / envelope_sum);
        // The separable form: exp(i·k·(x cos θ + y sin θ)) = exp(i·k·cos θ·x) · exp(i·k·sin θ·y).
        GaborKernels::Separable& s = kernels.separable.emplace_back();
        // cos 90° is 6e-17, not 0: a component that small is 0, so that the sine taps along that
        // axis vanish and gabor() can skip them.
        auto component = [&](double c) { return std::abs(c) < 1e-12 ? 0.0 : k * c; };
        const double kx = component(std::cos(theta)), ky = component(std::sin(theta));
        for (int j = 0; j <= half; ++j) {
            const double g = gauss(j);
            s.row_cos.push_back(static_cast<float>(g * std::cos(kx * j)));
            s.row_sin.push_back(static_cast<float>(g * std::sin(kx * j)));
            s.col_cos.push_back(static_cast<float>(g * std::cos(ky * j) / envelope_sum));
            s.col_sin.push_back(static_cast<float>(g * std::sin(ky * j) / envelope_sum));
            s.col_dc.push_back(static_cast<float>(dc * g / envelope_sum));
        }
    }
    return kernels;
}

}  // namespace saccade::model
