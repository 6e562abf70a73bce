// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The frame's surround: what both backends take as the frame (src/model/feature_maps.hpp). Beyond its
// borders a camera sees nothing, so the frame is extended by two pixels of the map level on each
// side (of the last centre level, where that is coarser: the maps must start on a pixel of every
// level they are made at) with its own mirror image (reflect-101) at that level's resolution: the
// scene's coarse layout goes on past the border, its detail does not. A border then makes no edge of its own
// (as a constant would), and the pixels near it are not made of the same samples counted twice
// (as a plain mirror's are, which lets every level's border pixels vary half as much again as the
// others and pull the fixations to the borders of a frame of noise).
#include <algorithm>
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade {

// The level whose pixels the surround is measured in, and its width on each side in frame pixels.
inline int surround_level(const FeatureMapsConfig& scales) { return std::max(scales.map_level, std::ranges::max(scales.centers)); }
inline int surround_width(int level) { return 2 << level; }

// The frame's pixels in a map of level `level` of the frame with its surround.
inline cv::Rect inside_frame(cv::Size frame, int surround, int level) {
    const int step = 1 << level;
    return {surround >> level, surround >> level, (frame.width + step - 1) / step, (frame.height + step - 1) / step};
}

class FrameSurround {
public:
    // `bgr` (CV_8UC3) inside its surround: CV_8UC3 of (W + 2P) × (H + 2P), P = surround_width(level).
    // The buffers are kept from frame to frame of one size.
    const cv::Mat& make(const cv::Mat& bgr, int level);

private:
    struct Tap {
        int i0, i1;  // the two small pixels a padded pixel lies between, along one axis
        float w1;    // the weight of i1
    };
    static Tap tap(int padded, int P, int frame_side, int small_side, int step);
    void prepare(cv::Size frame, int level);

    cv::Size frame_;
    int level_ = -1;
    cv::Mat small_;                  // the frame at the level's resolution (block means), near its borders
    cv::Mat across_;                 // small_ interpolated along x to every padded column
    cv::Mat padded_;
    std::vector<Tap> columns_, rows_;  // per padded column, per padded row
    std::array<std::vector<int>, 4> sums_;  // block_means' column sums, per band
};

}  // namespace saccade
