// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// 3. disparity: D from the cascade correlation of the two images' I^(2); 0 without a right image.
#include <array>

#include "vulkan/passes/fovea_passes.hpp"

namespace saccade::vulkan {

namespace {

constexpr std::array kernels{Kernel::disparity};

void record(const FoveaRecording& rec) {
    const FoveaLayout& l = rec.l;
    rec.r.dispatch(Kernel::disparity,
                   DisparityParams{l.I2(l.features), l.I2(l.features_right), l.windows, l.shift, l.D, rec.size(), rec.levels(),
                                   rec.config.disparity_range, rec.config.disparity_patch, rec.stereo ? 1u : 0u},
                   1);
    rec.r.pass_barrier();
}

}  // namespace

const FoveaPass disparity_pass{Pass::disparity, kernels, record};

}  // namespace saccade::vulkan
