// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What both backends share about the frame's levels and feature maps.
//
// Levels: pixel i of level l sits at pixel i·2^l of the frame (pyr_down keeps the even samples).
// The pyramid's levels cover the whole frame: the last pixel of each lies at or beyond the
// frame's last (n_{l+1} = ⌊n_l/2⌋ + 1, one pixel more than ⌈n_l/2⌉ where n_l is even), so that a
// coarse level's surround is interpolated, never extrapolated, anywhere in the frame. The maps at
// a level (feature, conspicuity, saliency, surprise) hold the pixels that lie inside the frame
// (m_{l+1} = ⌈m_l/2⌉): no map pixel stands for a place outside it.
//
// Feature maps: k = channel · pairs + pair; channels I, RG+, RG−, BY+, BY− and then one per
// orientation θ; pairs (c, s) for each center c, for each δ, s = c + δ. The colour opponents are
// split by sign (a red centre in a green surround and a green centre in a red surround are
// different maps, which N(·) weighs apart: Itti & Koch's double-opponent cells, and what makes a
// red bar among green ones pop out); orientation energy counts where the centre has more of it
// than the surround.
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade {

inline cv::Size pyramid_level_below(cv::Size size) { return {size.width / 2 + 1, size.height / 2 + 1}; }
inline cv::Size map_level_below(cv::Size size) { return {(size.width + 1) / 2, (size.height + 1) / 2}; }

struct LevelSizes {
    std::vector<cv::Size> pyramid;  // levels 0 … levels − 1, covering the frame
    std::vector<cv::Size> maps;     // the same levels' pixels inside the frame
};

inline LevelSizes level_sizes(cv::Size frame, int levels) {
    LevelSizes sizes{{frame}, {frame}};
    for (int l = 1; l < levels; ++l) {
        sizes.pyramid.push_back(pyramid_level_below(sizes.pyramid.back()));
        sizes.maps.push_back(map_level_below(sizes.maps.back()));
    }
    return sizes;
}

struct CenterSurroundPair {
    int center, surround;
};

inline std::vector<CenterSurroundPair> center_surround_pairs(const FeatureMapsConfig& config) {
    std::vector<CenterSurroundPair> pairs;
    for (int c : config.centers)
        for (int delta : config.deltas) pairs.push_back({c, c + delta});
    return pairs;
}

// The pyramid's planes: I, RG, BY.
inline constexpr int pyramid_planes = 3;

// How a feature map takes the centre–surround difference d = F(c) − F(s)↑.
enum class Contrast {
    absolute,  // |d|
    on,        // max(d, 0): more in the centre
    off,       // max(−d, 0): more in the surround
};

// The feature channels before the orientations: the plane each reads and its contrast.
struct ColourFeature {
    const char* name;
    int plane;
    Contrast contrast;
};
inline constexpr std::array<ColourFeature, 5> colour_features{{{"I", 0, Contrast::absolute},
                                                               {"RG+", 1, Contrast::on},
                                                               {"RG-", 1, Contrast::off},
                                                               {"BY+", 2, Contrast::on},
                                                               {"BY-", 2, Contrast::off}}};
inline constexpr int colour_channels = static_cast<int>(colour_features.size());
inline constexpr Contrast orientation_contrast = Contrast::on;

inline int feature_channels(int orientations) { return colour_channels + orientations; }

// "I", "RG+", "RG-", "BY+", "BY-", then "O0", "O45", … for channel 5 + θ.
inline std::string feature_map_name(int channel, int orientations) {
    if (channel < colour_channels) return colour_features[channel].name;
    // Appended rather than "O" + to_string(…): GCC 12 at -O3 warns falsely (-Wrestrict) on the latter.
    std::string name = "O";
    name += std::to_string(180 * (channel - colour_channels) / orientations);
    return name;
}

}  // namespace saccade
