// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 1. fovea: F and ΔF of the frame, and of the right image where one comes (without a previous
// frame: its ΔF is 0).
#include <array>

#include "vulkan/passes/fovea_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::fovea};

void record(const FoveaRecording& rec) {
    Recorder& r = rec.r;
    const FoveaLayout& l = rec.l;
    const uint32_t groups_x = groups(l.cells, r.local_size(Kernel::fovea).x);
    r.dispatch(Kernel::fovea,
               FoveaParams{l.frame, rec.input_width, l.windows, rec.size(), rec.levels(), l.F, l.difference, l.previous, l.primed},
               groups_x);
    if (rec.stereo)
        r.dispatch(Kernel::fovea,
                   FoveaParams{l.right, rec.input_width, l.windows, rec.size(), rec.levels(), l.F_right, l.difference_right,
                               l.previous_right, l.unprimed},
                   groups_x);
    r.pass_barrier();
}

}  // namespace

const FoveaPass fovea_pass{Pass::fovea, kernels, record};

}  // namespace saccade::vulkan
