// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the controller decided at a frame, in the form the reports read: one line of
// timeline.jsonl, which the program writes.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/attention/state_machine.hpp"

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

class AttentionController;
struct Decision;
// The record of what the controller decided at `frame` with `context`, with the targets' names.
struct FrameContext;
FrameRecord to_record(const Decision& decision, const FrameContext& context, long frame, const AttentionController& controller);

}  // namespace saccade
