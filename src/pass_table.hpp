// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pass table of DESIGN.md: the spine that every backend mirrors pass for pass. Each pass is
// one CPU function in src/cpu/<name>.cpp (and, on the Vulkan backend, one shader <name>.comp).
// Two models share it: Itti's (model: itti, the default) and Gonçalves' fovea (model: goncalves).
#include <algorithm>
#include <array>
#include <string_view>

namespace saccade {

enum class Pass {
    channels, pyr_down, gabor, center_surround, normalize, across_scale_sum, saliency, surprise,
    fovea, gaussian_derivatives, disparity, fovea_saliency,
};

// The passes of each model, in the order they run.
inline constexpr std::array<Pass, 8> itti_passes{Pass::channels,        Pass::pyr_down,  Pass::gabor,
                                                 Pass::center_surround, Pass::normalize, Pass::across_scale_sum,
                                                 Pass::saliency,        Pass::surprise};
inline constexpr std::array<Pass, 4> goncalves_passes{Pass::fovea, Pass::gaussian_derivatives, Pass::disparity, Pass::fovea_saliency};
inline constexpr std::size_t pass_count = static_cast<std::size_t>(Pass::fovea_saliency) + 1;
inline constexpr std::size_t max_model_passes = std::max(itti_passes.size(), goncalves_passes.size());

constexpr std::string_view pass_name(Pass pass) {
    constexpr std::array<std::string_view, pass_count> names{"channels",  "pyr_down",         "gabor",    "center_surround",
                                                     "normalize", "across_scale_sum", "saliency", "surprise",
                                                     "fovea",     "gaussian_derivatives", "disparity", "fovea_saliency"};
    return names[static_cast<int>(pass)];
}

}  // namespace saccade
