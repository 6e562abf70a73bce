// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a user would pick instead of saccade, timed on the same frames: OpenCV's saliency module.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bench/command/timing_row.hpp"

namespace saccade::cli {

// Spectral residual, fine-grained static saliency and BinWang motion saliency (grey
// conversion included: saccade's rows include its own colour channels). The first `warmup`
// frames are not timed.
std::vector<TimingRow> peer_rows(const std::vector<cv::Mat>& frames, int warmup, const std::string& size);

// Each peer row's median over saccade's "maps" median of the same size on the cpu and the vulkan
// backend, where those rows exist.
void add_ratios(std::vector<TimingRow>& peers, const std::vector<TimingRow>& saccade_rows);

}  // namespace saccade::cli
