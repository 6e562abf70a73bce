// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 2. gaussian_derivatives: I^(0), I^(1), I^(2) and M of the frame, and I^(2) of the right image.
#include <array>

#include "vulkan/passes/fovea_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::gaussian_derivatives};

void record(const FoveaRecording& rec) {
    Recorder& r = rec.r;
    const FoveaLayout& l = rec.l;
    const LocalSize& group = r.local_size(Kernel::gaussian_derivatives);
    const auto derivatives = [&](uint32_t F, uint32_t difference, uint32_t features) {
        r.dispatch(Kernel::gaussian_derivatives,
                   GaussianDerivativesParams{F, difference, features, l.taps, rec.radius, rec.size(), rec.levels()},
                   groups(rec.size(), group.x), groups(rec.size() * rec.levels(), group.y));
    };
    derivatives(l.F, l.difference, l.features);
    if (rec.stereo) derivatives(l.F_right, l.difference_right, l.features_right);
    r.pass_barrier();
}

}  // namespace

const FoveaPass gaussian_derivatives_pass{Pass::gaussian_derivatives, kernels, record};

}  // namespace saccade::vulkan
