// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 2. pyr_down, level by level from the first that channels did not make.
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::pyr_down};

void record(const IttiRecording& rec) {
    Recorder& r = rec.r;
    const FrameLayout& l = rec.l;
    const int levels = static_cast<int>(l.sizes.size());
    for (int level = l.level0_on_device ? 1 : 2; level < levels; ++level) {
        const cv::Size size = l.sizes[level];
        const glm::uvec2 grid = pyr_down_grid(size, r.local_size(Kernel::pyr_down), pyr_down_block_height);
        r.dispatch(Kernel::pyr_down, PyrDownParams{l.pyramid[level - 1], l.pyramid[level], extent(l.sizes[level - 1]), extent(size)},
                   grid.x, grid.y);
        r.pass_barrier();
    }
}

}  // namespace

const IttiPass pyr_down_pass{Pass::pyr_down, kernels, record};

}  // namespace saccade::vulkan
