// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A FrameRecord as one line of timeline.jsonl.
#include <nlohmann/json.hpp>

#include "saccade/attention/frame_record.hpp"

namespace saccade {

// {"frame", "mode", "state", "foa": {"x","y","w","h"} or null, "target", "detections",
//  "uncertainty_bits", "estimate": [...] or null, "view_moved", "transitions", "ms": {stage: ms}}; an uncertainty that is not finite is
// written as null, as JSON has no infinity.
nlohmann::ordered_json to_json(const FrameRecord& record);

}  // namespace saccade
