// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/report/frame_json.hpp"

#include <cmath>

namespace saccade {

namespace {

nlohmann::ordered_json box_json(const cv::Rect& box) {
    return {{"x", box.x}, {"y", box.y}, {"w", box.width}, {"h", box.height}};
}

}  // namespace

nlohmann::ordered_json to_json(const FrameRecord& record) {
    nlohmann::ordered_json detections = nlohmann::ordered_json::array();
    for (const DetectionRecord& d : record.detections) detections.push_back({{"identity", d.identity}, {"box", box_json(d.box)}});
    nlohmann::ordered_json names = nlohmann::ordered_json::array();
    for (const auto& fired : record.transitions) names.push_back(fired.name);
    nlohmann::ordered_json bits;  // null
    if (record.uncertainty_bits && std::isfinite(*record.uncertainty_bits)) bits = *record.uncertainty_bits;
    return {{"frame", record.frame},
            {"mode", to_string(mode_of(record.state))},
            {"state", to_string(record.state)},
            {"foa", record.foa ? box_json(*record.foa) : nlohmann::ordered_json()},
            {"target", record.target ? nlohmann::ordered_json(*record.target) : nlohmann::ordered_json()},
            {"detections", detections},
            {"uncertainty_bits", bits},
            {"estimate", record.estimate.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(record.estimate)},
            {"view_moved", record.view_moved},
            {"transitions", names},
            {"ms", record.ms}};
}

}  // namespace saccade
