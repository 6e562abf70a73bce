// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/fovea_passes.hpp"

namespace saccade::cpu {

void fovea_saliency(const DerivativeMaps& features, const cv::Mat& D, const cv::Mat& E, const cv::Mat& P, const cv::Mat& T,
              const cv::Mat& H, const cv::Mat& W, const TaskWeights& w, cv::Mat& S) {
    const std::array<std::pair<const cv::Mat*, float>, 4> normalised{
        {{&features.I0, w.I0}, {&features.I1, w.I1}, {&features.I2, w.I2}, {&features.M, w.M}}};
    std::array<float, 4> scale{};  // w / max, 0 for a map without a maximum
    for (std::size_t f = 0; f < normalised.size(); ++f) {
        double hi = 0;
        cv::minMaxLoc(*normalised[f].first, nullptr, &hi);
        scale[f] = hi > 0 ? normalised[f].second / static_cast<float>(hi) : 0.0f;
    }
    const std::array<std::pair<const cv::Mat*, float>, 4> unweighted{{{&E, w.E}, {&P, w.P}, {&T, w.T}, {&H, w.H}}};  // not the scene's: W leaves them
    S.create(features.I0.size(), CV_32F);
    for (int y = 0; y < S.rows; ++y)
        for (int x = 0; x < S.cols; ++x) {
            float s = 0;
            for (std::size_t f = 0; f < normalised.size(); ++f) s += normalised[f].first->at<float>(y, x) * scale[f];
            s += D.at<float>(y, x) * w.D;
            s *= W.at<float>(y, x);
            for (const auto& [map, weight] : unweighted) s += map->at<float>(y, x) * weight;
            S.at<float>(y, x) = s;
        }
}

}  // namespace saccade::cpu
