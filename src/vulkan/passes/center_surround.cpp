// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 4. center_surround: one dispatch per (c, s) pair, its maps four at a time in z; then every
// feature map to the map level.
#include <algorithm>
#include <array>
#include <cmath>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::center_surround, Kernel::reduce_maps};

void record(const IttiRecording& rec) {
    Recorder& r = rec.r;
    const FrameLayout& l = rec.l;
    const auto orientations = static_cast<uint32_t>(l.orientations);
    const auto theta_groups = static_cast<uint32_t>(l.orientation_groups);
    const auto pairs = static_cast<uint32_t>(l.pairs.size());
    for (uint32_t p = 0; p < pairs; ++p) {
        const auto [c, s] = l.pairs[p];
        const CenterSurroundParams params{l.pyramid[c], l.pyramid[s], l.gabor[c], l.gabor[s], extent(l.sizes[c]),
                                          extent(l.sizes[s]), extent(l.map_sizes[c]), std::ldexp(1.0f, c - s), l.features[p],
                                          l.feature_stride, orientations};
        const LocalSize& group = r.local_size(Kernel::center_surround);
        r.dispatch(Kernel::center_surround, params, groups(groups(l.map_sizes[c].width, center_surround_run), group.x), groups(l.map_sizes[c].height, group.y),
                   1 + theta_groups);
    }
    r.pass_barrier();
    // Every feature map to the map level: level by level down from the finest centre, four maps a
    // workgroup's lanes, then those at or above it copied or interpolated.
    const glm::uvec2 frame = extent(l.sizes[0]);  // with its surround: every map is of it
    const auto channels = static_cast<uint32_t>(feature_channels(l.orientations));
    for (int step = l.first_gabor_level; step < l.map_level; ++step) {
        const auto at_step = static_cast<uint32_t>(std::ranges::count_if(l.pairs, [&](const auto& p) { return p.center <= step; }));
        const glm::uvec2 grid = pyr_down_grid(l.map_sizes[step + 1], r.local_size(Kernel::reduce_maps), reduce_maps_block_height);
        r.dispatch(Kernel::reduce_maps, ReduceMapsParams{l.feature_table, step, l.map_level, pairs, frame, at_step, channels},
                   grid.x, grid.y, groups(channels * at_step, 4));
        r.pass_barrier();
    }
    const auto at_or_above = static_cast<uint32_t>(std::ranges::count_if(l.pairs, [&](const auto& p) { return p.center >= l.map_level; }));
    if (at_or_above > 0) {
        r.dispatch(Kernel::reduce_maps, ReduceMapsParams{l.feature_table, -1, l.map_level, pairs, frame, at_or_above, channels}, 1,
                   1, channels * at_or_above);
        r.pass_barrier();
    }
}

}  // namespace

const IttiPass center_surround_pass{Pass::center_surround, kernels, record};

}  // namespace saccade::vulkan
