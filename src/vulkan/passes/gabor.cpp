// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 3. gabor: along the rows of every level, then along the columns; θ in fours in z.
#include <algorithm>
#include <array>
#include <vector>

#include "vulkan/passes/itti_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::gabor_rows, Kernel::gabor_columns};

void record(const IttiRecording& rec) {
    Recorder& r = rec.r;
    const FrameLayout& l = rec.l;
    const int levels = static_cast<int>(l.sizes.size());
    const auto theta_groups = static_cast<uint32_t>(l.orientation_groups);
    const int radius = rec.config.gabor.size / 2;
    // A workgroup's span of outputs: `gabor_run` along the direction of the filter per invocation.
    const auto gabor = [&](Kernel kernel, const std::vector<uint32_t>& src, const std::vector<uint32_t>& dst, glm::uvec2 run) {
        const LocalSize& group = r.local_size(kernel);
        const glm::uvec2 span(run.x * group.x, run.y * group.y);
        for (int first = l.first_gabor_level; first < levels; first += static_cast<int>(gabor_levels_per_dispatch)) {
            GaborParams params{l.gabor_taps, radius, theta_groups, 0, {}, {}, {}, {}};
            uint32_t tiles = 0;
            for (int level = first; level < std::min(levels, first + static_cast<int>(gabor_levels_per_dispatch)); ++level) {
                const cv::Size size = l.sizes[level];
                const uint32_t k = params.levels++;
                params.src[k] = src[level];
                params.dst[k] = dst[level];
                params.width[k] = static_cast<uint32_t>(size.width);
                params.height[k] = static_cast<uint32_t>(size.height);
                tiles += groups(params.width[k], span.x) * groups(params.height[k], span.y);
            }
            r.dispatch(kernel, params, tiles, 1, theta_groups);
        }
        r.pass_barrier();
    };
    gabor(Kernel::gabor_rows, l.pyramid, l.gabor_rows, {gabor_run, 1});
    gabor(Kernel::gabor_columns, l.gabor_rows, l.gabor, {1, gabor_run});
}

}  // namespace

const IttiPass gabor_pass{Pass::gabor, kernels, record};

}  // namespace saccade::vulkan
