// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 6. across_scale_sum: Ī, C̄ and ⊕ N(O_θ), then Ō = Σ_θ N(⊕ N(O_θ)).
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::across_scale_sum, Kernel::across_scale_sum_orientation};

void record(const IttiRecording& rec) {
    Recorder& r = rec.r;
    const FrameLayout& l = rec.l;
    const auto orientations = static_cast<uint32_t>(l.orientations);
    const auto pairs = static_cast<uint32_t>(l.pairs.size());
    const cv::Size map = l.map_size();
    r.dispatch(Kernel::across_scale_sum,
               AcrossScaleSumParams{l.feature_table, pairs, l.map_level, extent(map), l.conspicuity, l.orientation_sums, extent(l.sizes[0])},
               groups(groups(map.width, across_scale_sum_run), r.local_size(Kernel::across_scale_sum).x), groups(map.height, r.local_size(Kernel::across_scale_sum).y),
               2 + orientations);
    r.pass_barrier();
    const auto map_words = static_cast<uint32_t>(l.map_words(l.map_level));
    r.dispatch(Kernel::across_scale_sum_orientation,
               AcrossScaleSumOrientationParams{l.orientation_sums, orientations, l.conspicuity + 2 * map_words, extent(map),
                                               normalize_params(l), l.iterative_scratch},
               1);
    r.pass_barrier();
}

}  // namespace

const IttiPass across_scale_sum_pass{Pass::across_scale_sum, kernels, record};

}  // namespace saccade::vulkan
