// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 4. fovea_saliency: Gonçalves' eq. 7 with the low-level weights, S = W·(Σ w·feature) + Σ w·map.
#include <array>

#include "vulkan/passes/fovea_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::fovea_saliency};

void record(const FoveaRecording& rec) {
    const FoveaLayout& l = rec.l;
    rec.r.dispatch(Kernel::fovea_saliency, FoveaSaliencyParams{l.features, l.D, l.maps, l.S, l.cells, l.weights}, 1);
}

}  // namespace

const FoveaPass fovea_saliency_pass{Pass::fovea_saliency, kernels, record};

}  // namespace saccade::vulkan
