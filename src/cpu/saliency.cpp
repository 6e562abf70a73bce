#include "cpu/passes.hpp"

namespace saccade::cpu {

void saliency(const std::array<cv::Mat, 3>& conspicuity, const WeightsConfig& weights,
              const NormalizeConfig& config, cv::Mat& S, cv::Mat& scratch) {
    const std::array<float, 3> w{weights.intensity, weights.color, weights.orientation};
    const float total = w[0] + w[1] + w[2];
    S.create(conspicuity[0].size(), CV_32F);
    S.setTo(0);
    for (int f = 0; f < 3; ++f) {
        if (w[f] == 0) continue;
        normalize(conspicuity[f], config, scratch);
        cv::scaleAdd(scratch, w[f] / total, S, S);
    }
}

}  // namespace saccade::cpu
