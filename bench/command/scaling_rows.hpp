// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// How the maps' time grows: with the frame size (320×240 to 1920×1080) and with the number of
// camera streams in one PipelineBatch (1, 2, 4, 8).
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bench/command/timing_row.hpp"
#include "saccade/pipeline.hpp"

namespace saccade::cli {

// Tasks "scaling maps" (one row per size, frames read again from `input`; 320×240 with a pyramid
// one octave shorter, which the row's note says) and "batch of N streams"
// (a whole batch's call on `frames`, every stream given the same frame). Throws saccade::Error
// when the backend cannot run.
std::vector<TimingRow> scaling_rows(Backend backend, const std::filesystem::path& input,
                                    const std::vector<cv::Mat>& frames, int warmup, const std::string& size);

}  // namespace saccade::cli
