// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <optional>

#include <opencv2/core.hpp>

#include "saccade/attention/host_config.hpp"

namespace saccade {

// A focus of attention in the bottom-up states: the region around a maximum of the attention
// map (LS, or S), in input pixels.
struct FoaRegion {
    cv::Rect box;      // inside the input image
    cv::Point2f peak;  // the maximum, at the input position of its map pixel (as attend())
    float value = 0;   // the map's value there, weighed by the inhibition of return
};

// Selects FOAs from attention maps at the map level (Sec. III-A of the main paper): the
// salient/surprising regions are viewed one after another in descending value. A region is the
// connected area around the highest maximum above config.fraction of it; its box, scaled to the
// input with config.margin on each side, has a side within [min_side, max_side]; a region
// larger than that is cut around its maximum. Each selected box is inhibited (inhibition of return, IOR): the map is weighed
// by 1 − I there, I = 1 at once, fading by ior_decay each frame while the view is still.
class FoaSelector {
public:
    explicit FoaSelector(const FoaConfig& config) : config_(config) {}

    // The next region of `map` (CV_32F) for an input of `input_size`, inhibited from now on;
    // none when nothing above zero is left. Repeated calls on one map give its regions in
    // descending value. A map of another size than the last one starts without inhibition:
    // the old locations mean nothing in it. Throws saccade::Error for an empty or non-CV_32F
    // map or an empty input size.
    std::optional<FoaRegion> next(const cv::Mat& map, cv::Size input_size);
    // One frame passed with the view still: I ← ior_decay · I.
    void decay();
    // The camera moved: the inhibited map pixels no longer show what was attended.
    void view_moved();

private:
    FoaConfig config_;
    cv::Mat inhibition_;  // I ∈ [0, 1] per map pixel
    cv::Mat weighed_;     // map · (1 − I)
    cv::Mat fill_mask_;   // cv::floodFill's mask, one pixel wider on each side than the map
};

// The FOA in the top-down states (Sec. III-B): the region around the target's last box, grown
// by config.margin on each side, at least min_side wide and high, inside the input.
cv::Rect top_down_foa(const cv::Rect& target, cv::Size input_size, const FoaConfig& config);

}  // namespace saccade
