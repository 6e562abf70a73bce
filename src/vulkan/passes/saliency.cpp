// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 7. saliency: S = G ∗ (Σ w_f N(F̄_f) / Σ w_f); the weights are push constants, so that a change
// of them re-records the frame's commands.
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::saliency};

void record(const IttiRecording& rec) {
    const FrameLayout& l = rec.l;
    const WeightsConfig& w = rec.config.weights;
    const float total = w.intensity + w.color + w.orientation;
    rec.r.dispatch(Kernel::saliency,
                   SaliencyParams{l.conspicuity, l.saliency_scratch, l.saliency, extent(l.map_size()), normalize_params(l),
                                  glm::vec3(w.intensity / total, w.color / total, w.orientation / total), l.blur_taps,
                                  l.blur_reach, l.iterative_scratch},
                   1);
    rec.r.pass_barrier();
}

}  // namespace

const IttiPass saliency_pass{Pass::saliency, kernels, record};

}  // namespace saccade::vulkan
