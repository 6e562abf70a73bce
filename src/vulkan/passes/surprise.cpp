// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 8. surprise: LS from S and the beliefs kept in the arena from frame to frame.
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::surprise};

void record(const IttiRecording& rec) {
    const FrameLayout& l = rec.l;
    const SurpriseConfig& s = rec.config.surprise;
    const auto map_words = static_cast<uint32_t>(l.map_words(l.map_level));
    rec.r.dispatch(Kernel::surprise,
                   SurpriseParams{l.saliency, l.surprise, l.n_previous, l.alpha, l.beta, map_words, s.A, s.B, s.xi,
                                  s.formula == SurpriseFormula::as_printed ? 1u : 0u,
                                  s.memory == SurpriseMemory::accumulate ? 1u : 0u},
                   1);
}

}  // namespace

const IttiPass surprise_pass{Pass::surprise, kernels, record};

}  // namespace saccade::vulkan
