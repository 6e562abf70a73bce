// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// saccade's own rows on one backend: the maps (saliency and surprise, upload and download
// included), each pass's time (device time on Vulkan, wall time on the CPU) and a whole
// controller step.
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bench/command/timing_row.hpp"
#include "saccade/pipeline.hpp"

namespace saccade::cli {

// Throws saccade::Error when the backend cannot run (no Vulkan device).
// The stream's device memory where it holds any (the Vulkan backend), for its maps rows.
std::optional<double> device_mib(const Pipeline& pipeline);

std::vector<TimingRow> pipeline_rows(Backend backend, const std::vector<cv::Mat>& frames, int warmup,
                                     const std::string& size);

}  // namespace saccade::cli
