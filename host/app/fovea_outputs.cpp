// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/fovea_outputs.hpp"

namespace saccade::cli {

cv::Mat fovea_picture(const FoveaMaps& maps, const cv::Mat& stack) {
    const cv::Rect& image = maps.windows.front();
    cv::Mat picture(image.size(), CV_32F, cv::Scalar(0));
    const int n = maps.size;
    for (int k = 0; k < static_cast<int>(maps.windows.size()); ++k) {
        const cv::Mat level = maps.level(stack, k);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) picture(cell_rect(maps.windows[k], n, {i, j})).setTo(level.at<float>(j, i));
    }
    return picture;
}

std::vector<Fixation> as_fixations(const std::vector<FoveaFixation>& fixations) {
    std::vector<Fixation> marks;
    for (const FoveaFixation& f : fixations) marks.push_back({f.position, f.saliency});
    return marks;
}

nlohmann::ordered_json describe_fixations(const std::vector<FoveaFixation>& fixations) {
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const FoveaFixation& f : fixations)
        list.push_back({{"x", f.position.x}, {"y", f.position.y}, {"value", f.saliency}, {"level", f.level}});
    return list;
}

}  // namespace saccade::cli
