#pragma once
// The 42 feature maps as both backends number and name them: feature map k = channel · pairs +
// pair, channels I, RG, BY and then one per orientation θ; pairs (c, s) for each center c, for
// each δ, s = c + δ.
#include <array>
#include <string>
#include <vector>

#include "saccade/config.hpp"

namespace saccade {

struct CenterSurroundPair {
    int center, surround;
};

inline std::vector<CenterSurroundPair> center_surround_pairs(const FeatureMapsConfig& config) {
    std::vector<CenterSurroundPair> pairs;
    for (int c : config.centers)
        for (int delta : config.deltas) pairs.push_back({c, c + delta});
    return pairs;
}

inline constexpr std::array<const char*, 3> colour_channel_names{"I", "RG", "BY"};

// "I", "RG", "BY", then "O0", "O45", … for channel 3 + θ.
inline std::string feature_map_name(int channel, int orientations) {
    if (channel < 3) return colour_channel_names[channel];
    // Appended rather than "O" + to_string(…): GCC 12 at -O3 warns falsely (-Wrestrict) on the latter.
    std::string name = "O";
    name += std::to_string(180 * (channel - 3) / orientations);
    return name;
}

}  // namespace saccade
