// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/passes.hpp"
#include "saccade/error.hpp"

namespace saccade::cpu {

void across_scale_sum(const std::vector<const cv::Mat*>& maps, cv::Mat& sum) {
    if (maps.empty()) throw Error("across_scale_sum: no map to add");
    sum.create(maps.front()->size(), CV_32F);
    sum.setTo(0);
    for (const cv::Mat* map : maps) sum += *map;
}

}  // namespace saccade::cpu
