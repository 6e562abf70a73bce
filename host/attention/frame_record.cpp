// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/frame_record.hpp"

#include <cmath>

#include "saccade/attention/attention_controller.hpp"

namespace saccade {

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
