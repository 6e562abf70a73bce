// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A pass of the Vulkan backend as one unit (src/vulkan/passes/<pass>.cpp, as src/cpu/<pass>.cpp on
// the CPU side): the kernels it dispatches and the function that records them, and the barrier
// after them, into the frame's command buffer. Recording: what the model's passes record with.
#include <span>
#include <vector>

#include "pass_table.hpp"
#include "vulkan/kernels.hpp"
#include "vulkan/pass_timer.hpp"

namespace saccade::vulkan {

template <class Recording>
struct PassRecord {
    Pass pass;
    std::span<const Kernel> kernels;  // those record() dispatches
    void (*record)(const Recording&);
};

// Every kernel of a model's passes, for Gpu::prepare: the device compiles those only.
template <class Passes>
std::vector<Kernel> kernels_of(const Passes& passes) {
    std::vector<Kernel> kernels;
    for (const auto* pass : passes) kernels.insert(kernels.end(), pass->kernels.begin(), pass->kernels.end());
    return kernels;
}

// Each pass in order, with a timestamp after it.
template <class Passes, class Recording>
void record_passes(const Passes& passes, const Recording& recording, PassTimer& timer) {
    for (const auto* pass : passes) {
        pass->record(recording);
        timer.record_end_of(recording.r.commands(), pass->pass);
    }
}

}  // namespace saccade::vulkan
