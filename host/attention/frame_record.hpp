// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// One line of timeline.jsonl: what the host decided at a frame, in the form the reports read.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "attention/state_machine.hpp"

namespace saccade {

struct DetectionRecord {
    int identity = 0;
    cv::Rect box;
};

struct FrameRecord {
    long frame = 0;
    State state = State::BU_e;
    std::optional<cv::Rect> foa;
    std::optional<std::string> target;          // the current target's name; none in BU_e
    std::vector<DetectionRecord> detections;
    std::optional<double> uncertainty_bits;     // none without a detection of the target
    std::vector<double> estimate;               // Decision::estimate; empty without a track
    bool view_moved = false;                    // FrameContext::view_moved: LS reset, the FOA from S
    struct Fired {
        std::string name;                   // bt, tt, …
        std::optional<std::string> target;  // the target it concerns
    };
    std::vector<Fired> transitions;             // the transitions fired at this frame, in order
    std::map<std::string, double> ms;           // stage → milliseconds
};

// {"frame", "mode", "state", "foa": {"x","y","w","h"} or null, "target", "detections",
//  "uncertainty_bits", "estimate": [...] or null, "view_moved", "transitions", "ms": {stage: ms}}; an uncertainty that is not finite is
// written as null, as JSON has no infinity.
nlohmann::ordered_json to_json(const FrameRecord& record);

class AttentionController;
struct Decision;
// The record of what the controller decided at `frame` with `context`, with the targets' names.
struct FrameContext;
FrameRecord to_record(const Decision& decision, const FrameContext& context, long frame, const AttentionController& controller);

}  // namespace saccade
