// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <array>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/export.hpp"
#include "saccade/pass_time.hpp"

namespace saccade SACCADE_EXPORT {

// The three conspicuity maps of Itti et al.: Ī, C̄, Ō.
enum class Feature { intensity = 0, color = 1, orientation = 2 };
inline constexpr int feature_count = 3;
std::string to_string(Feature feature);

// One center–surround feature map before N(·), at level c: |I(c) − I(s)|, the colour opponents'
// difference by sign (RG+ = max(RG(c) − RG(s), 0), RG− = max(RG(s) − RG(c), 0), BY± likewise),
// orientation energy max(O(c) − O(s), 0).
struct FeatureMap {
    std::string name;  // "I", "RG+", "RG-", "BY+", "BY-" or "O0", "O45", "O90", "O135"
    int center = 0;    // c
    int surround = 0;  // s = c + δ
    cv::Mat map;       // CV_32F, ⌈input side / 2^c⌉: the pixels of level c inside the frame
};

// What one frame of saccade::Pipeline (the Itti model) produces: all maps are CV_32F at the map
// level (default 4: ⌈1/16⌉ of the input side; headers into the maps of the frame with its
// surround, so not continuous). The buffers are owned by the pipeline and overwritten by the next
// frame: clone what you keep.
struct Maps {
    std::array<cv::Mat, feature_count> conspicuity;  // Ī, C̄, Ō (⊕ of the normalised feature maps)
    cv::Mat saliency;                                // S, in [0, ceiling]
    cv::Mat surprise;                                // LS in bits; zero on the first frame
    std::vector<FeatureMap> features;                // the 54 feature maps, when asked for (their part inside the frame)
    cv::Size input_size;                             // the frame these maps come from
    int map_level = 0;
    long frame_index = 0;                            // counts from 0 since construction or reset()
    // Per-pass times, in pass-table order: always on the CPU backend; on the Vulkan backend on a
    // device with timestamps only, empty otherwise.
    std::vector<PassTime> pass_times;

    const cv::Mat& operator[](Feature f) const { return conspicuity[static_cast<int>(f)]; }
    // Where a map pixel lies in input pixel coordinates: pixel i of level l is the frame's i·2^l.
    cv::Point2f to_input(cv::Point map_pixel) const;
    // The inverse: where an input point lies in map pixel coordinates (fractional).
    cv::Point2f to_map(cv::Point2f input_point) const;
};

}  // namespace saccade
