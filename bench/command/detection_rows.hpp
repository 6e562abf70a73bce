// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The paper's Table I search rows: one and three Haar-cascade targets, in the FOA and in the
// whole image, on the same frames.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bench/command/timing_row.hpp"

namespace saccade::cli {

// The first `warmup` frames are searched but not timed. Throws saccade::Error when OpenCV's
// cascades are not installed.
std::vector<TimingRow> detection_rows(const std::vector<cv::Mat>& frames, int warmup, const std::string& size);

}  // namespace saccade::cli
