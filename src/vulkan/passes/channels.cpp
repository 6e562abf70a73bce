// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 1. channels: max(I), then the planes: level 0, or level 1 straight from the frame where no
// centre is at level 0 (its time then includes that of pyr_down to level 1).
#include <algorithm>
#include <array>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

// channels_max: at most this many workgroups, as lavapipe pays for each one's reduction: its
// barriers switch between the group's SIMD batches.
constexpr uint32_t max_channels_max_groups = 16;

constexpr std::array kernels{Kernel::channels_max, Kernel::channels, Kernel::channels_pyr_down};

void record(const IttiRecording& rec) {
    Recorder& r = rec.r;
    const FrameLayout& l = rec.l;
    const cv::Size input = l.sizes[0];
    const auto pixels = static_cast<uint32_t>(input.area());
    r.dispatch(Kernel::channels_max, ChannelsMaxParams{l.frame, pixels},
               std::min(groups(pixels, r.local_size(Kernel::channels_max).x), max_channels_max_groups));
    r.pass_barrier();
    const float threshold = rec.config.channels.intensity_threshold;
    if (l.level0_on_device) {
        r.dispatch(Kernel::channels, ChannelsParams{l.frame, l.pyramid[0], pixels, threshold},
                   groups(groups(pixels, 4), r.local_size(Kernel::channels).x));  // a quad of pixels per invocation
    } else {
        const cv::Size size = l.sizes[1];
        const glm::uvec2 grid = pyr_down_grid(size, r.local_size(Kernel::channels_pyr_down), channels_pyr_down_block_height);
        r.dispatch(Kernel::channels_pyr_down, ChannelsPyrDownParams{l.frame, l.pyramid[1], extent(input), extent(size), threshold},
                   grid.x, grid.y);
    }
    r.pass_barrier();
}

}  // namespace

const IttiPass channels_pass{Pass::channels, kernels, record};

}  // namespace saccade::vulkan
