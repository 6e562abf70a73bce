// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// `saccade run` with model goncalves: on a video no head moves, so the fovea follows its own
// fixations, each frame's fovea centred on the region of interest of the frame before (as
// `saccade saliency` does), with T and E as the visits leave them (FoveaAttention) and the
// weights of the profile goncalves.profile. The Itti model's attention controller (its task,
// states and detectors) does not run: its machine is the Itti model's.
#include "app/frame_source.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

struct RunOptions;

// Throws saccade::Error as run_controller() does; the outputs of the frames before are then
// complete and readable.
void run_fovea(const RunOptions& options, FrameSource source, const Config& config);

}  // namespace saccade::cli
