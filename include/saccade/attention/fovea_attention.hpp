// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Attention shifts with the goncalves model (Gonçalves, Sec. 4 and 6): the region of interest is
// the maximum of the saliency S on level 0, refined level by level inside it; each visit resets the visited map
// T and the interest E of its region, so that the region loses to the ones not visited since,
// and the fovea moves to the region of interest.
#include <array>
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

// The searched target's model (Sec. 6: "given a model, the system has to find a similar
// occurrence"), learnt from an example frame where the target's box is known: its I^(0), I^(1),
// I^(2) and M (each divided by the map's maximum over the fovea; the strongest level-0 cell
// whose centre lies in the box) and the same features' mean over the whole of level 0.
struct FeatureModel {
    std::array<float, 4> target{};  // I0, I1, I2, M
    std::array<float, 4> scene{};
};
// Throws saccade::Error when no level-0 cell centre lies in `target`.
FeatureModel feature_model(const FoveaMaps& maps, const cv::Rect& target);
// The search profile with each feature weight scaled by how far the target stands out of the
// scene in it, w_f · max(0, target_f − scene_f): the linear discriminant of the target against
// the average of the scene, so that S ranks cells by how much they resemble the target rather
// than by how strong they are.
TaskWeights search_weights(const TaskWeights& search, const FeatureModel& model);

}  // namespace saccade
