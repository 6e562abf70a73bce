#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

GaborKernels make_gabor_kernels(const GaborConfig& config) {
    GaborKernels kernels;
    const int half = config.size / 2;
    const double k = 2.0 * std::numbers::pi / config.wavelength;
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
        even -= envelope * (cv::sum(even)[0] / envelope_sum);
        kernels.even.emplace_back();
        kernels.odd.emplace_back();
        even.convertTo(kernels.even.back(), CV_32F, 1.0 / envelope_sum);
        odd.convertTo(kernels.odd.back(), CV_32F, 1.0 / envelope_sum);
    }
    return kernels;
}

void gabor(const cv::Mat& intensity, const GaborKernels& kernels, int theta, cv::Mat& energy, cv::Mat& scratch) {
    // Correlation (no kernel flip), reflect-101 borders: the shader does the same.
    cv::filter2D(intensity, energy, CV_32F, kernels.even[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
    cv::filter2D(intensity, scratch, CV_32F, kernels.odd[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
    cv::magnitude(energy, scratch, energy);
}

}  // namespace saccade::cpu
