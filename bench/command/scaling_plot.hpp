// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The scaling rows of `saccade bench --scaling` as a picture: milliseconds per frame against the
// frame size and per batch call against the streams in it, one line per backend.
#include <vector>

#include <opencv2/core.hpp>

#include "bench/command/timing_row.hpp"

namespace saccade::cli {

// Both axes logarithmic: the sizes span 27× in pixels, the times two decades between backends.
// Throws saccade::Error when `rows` hold no scaling rows.
cv::Mat plot_scaling(const std::vector<TimingRow>& rows, cv::Size size = {1200, 460});

}  // namespace saccade::cli
