#pragma once
// The pass table of DESIGN.md: the spine that every backend mirrors pass for pass. Each pass is
// one CPU function in src/cpu/<name>.cpp (and, on the Vulkan backend, one shader <name>.comp).
#include <array>
#include <string_view>

namespace saccade {

enum class Pass { channels, pyr_down, gabor, center_surround, normalize, across_scale_sum, saliency, surprise };

inline constexpr std::array<Pass, 8> all_passes{Pass::channels,        Pass::pyr_down,  Pass::gabor,
                                                Pass::center_surround, Pass::normalize, Pass::across_scale_sum,
                                                Pass::saliency,        Pass::surprise};

constexpr std::string_view pass_name(Pass pass) {
    constexpr std::array<std::string_view, 8> names{"channels",  "pyr_down",         "gabor",    "center_surround",
                                                    "normalize", "across_scale_sum", "saliency", "surprise"};
    return names[static_cast<int>(pass)];
}

}  // namespace saccade
