// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Attention shifts with the goncalves model (Gonçalves, Sec. 4 and 6): the region of interest is
// the maximum of the saliency S on level 0, refined level by level inside it; each visit resets the visited map
// T and the interest E of its region, so that the region loses to the ones not visited since,
// and the fovea moves to the region of interest.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "saccade/fovea.hpp"

namespace saccade {

struct FoveaFixation {
    cv::Point2f position;  // input pixels: the centre of the winning cell
    cv::Point region;      // the level-0 cell that holds it
    int level = 0;         // of the winning cell
    float saliency = 0;
};

// The region of interest of maps.S: the maximum on level 0, then on each finer level that covers
// it the maximum inside the cell chosen on the level above; the fixation is the finest cell's
// centre. Throws saccade::Error for empty maps.
FoveaFixation region_of_interest(const FoveaMaps& maps);

class FoveaAttention {
public:
    explicit FoveaAttention(const GoncalvesConfig& config);

    // The inputs for the next frame: T and E as the visits left them, the fovea centre at the
    // last fixation (none before the first: the image centre), H as set_haptic() left it, and
    // `weights`.
    FoveaInputs inputs(const TaskWeights& weights) const;
    // The region of interest of maps.S (region_of_interest), visited now: T = 0 there (T starts
    // again at 1 for every other region once all have been visited) and E = 0 there; E of a
    // region grows back linearly over as many fixations as there are regions, to 1 for a region
    // never visited.
    // Throws saccade::Error for maps of another fovea size or without S.
    FoveaFixation attend(const FoveaMaps& maps);
    // The haptic map H for the next inputs: size × size CV_32F of 0 and 1 (checked by the pipeline).
    void set_haptic(const cv::Mat& H) { H_ = H.clone(); }
    void reset();  // nothing visited, every region of interest

    const cv::Mat& T() const { return T_; }
    const cv::Mat& E() const { return E_; }

private:
    int size_;
    cv::Mat T_, E_, H_;
    std::vector<long> last_visit_;  // per region, −1 for never
    long fixations_ = 0;
    std::optional<cv::Point2f> centre_;
};

}  // namespace saccade
