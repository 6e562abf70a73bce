// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 5. normalize: N(·) of all feature maps, one workgroup each.
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::normalize};

void record(const IttiRecording& rec) {
    const FrameLayout& l = rec.l;
    rec.r.dispatch(Kernel::normalize,
                   NormalizeMapsParams{l.feature_table, normalize_params(l), l.map_level, extent(l.sizes[0]), l.iterative_scratch},
                   static_cast<uint32_t>(l.feature_count));
    rec.r.pass_barrier();
}

}  // namespace

const IttiPass normalize_pass{Pass::normalize, kernels, record};

}  // namespace saccade::vulkan
