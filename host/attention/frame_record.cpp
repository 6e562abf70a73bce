// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "attention/frame_record.hpp"

#include <cmath>

#include "attention/attention_controller.hpp"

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

FrameRecord to_record(const Decision& d, const FrameContext& context, long frame, const AttentionController& controller) {
    FrameRecord r{.frame = frame, .state = d.state, .foa = d.foa};
    r.view_moved = context.view_moved;
    if (const auto target = controller.machine().target()) r.target = controller.task()[*target].name;
    if (d.detection) r.detections.push_back({d.detection->identity, d.detection->box});
    if (!std::isnan(d.uncertainty_bits)) r.uncertainty_bits = d.uncertainty_bits;
    if (d.estimate) r.estimate.assign(d.estimate->begin(), d.estimate->end());
    for (const TransitionEvent& e : d.transitions) r.transitions.push_back({to_string(e.name), controller.task()[e.target].name});
    return r;
}

}  // namespace saccade
