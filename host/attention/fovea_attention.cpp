// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/fovea_attention.hpp"

#include <algorithm>
#include <string>

#include "saccade/error.hpp"

namespace saccade {

FoveaAttention::FoveaAttention(const GoncalvesConfig& config) : size_(config.size) { reset(); }

void FoveaAttention::reset() {
    T_ = cv::Mat::ones(size_, size_, CV_32F);
    E_ = cv::Mat::ones(size_, size_, CV_32F);
    H_ = cv::Mat::zeros(size_, size_, CV_32F);
    last_visit_.assign(static_cast<std::size_t>(size_) * size_, -1);
    fixations_ = 0;
    centre_.reset();
}

FoveaInputs FoveaAttention::inputs(const TaskWeights& weights) const {
    FoveaInputs in;
    in.centre = centre_;
    in.T = T_;
    in.E = E_;
    in.H = H_;
    in.weights = weights;
    return in;
}

FoveaFixation region_of_interest(const FoveaMaps& maps) {
    if (maps.empty()) throw Error("region_of_interest: no fovea maps");
    const int size = maps.size;
    // Coarse to fine (Sec. 4: "starting at the coarsest resolution level"): the winning region on
    // level 0, which covers the image, then on each finer level that covers it the winning cell
    // inside the cell chosen on the level above.
    FoveaFixation best;
    double hi = 0;
    cv::Point cell;
    cv::minMaxLoc(maps.S.rowRange(0, size), nullptr, &hi, nullptr, &cell);
    best.region = cell;
    const int levels = maps.S.rows / size;
    for (int k = 1; k < levels; ++k) {
        std::optional<cv::Point> finer;
        double finer_hi = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float v = maps.S.at<float>(k * size + y, x);
                if (cell_holding(maps.windows, size, k, {x, y}, k - 1) == cell && (!finer || v > finer_hi)) finer = cv::Point(x, y), finer_hi = v;
            }
        if (!finer) break;
        cell = *finer;
        hi = finer_hi;
        best.level = k;
    }
    best.saliency = static_cast<float>(hi);
    best.position = cell_centre(maps.windows, size, best.level, cell);
    return best;
}

FoveaFixation FoveaAttention::attend(const FoveaMaps& maps) {
    if (maps.empty() || maps.size != size_)
        throw Error("FoveaAttention: fovea maps of size " + std::to_string(size_) + " expected, got " +
                    (maps.empty() ? std::string("none") : std::to_string(maps.size)));
    const FoveaFixation best = region_of_interest(maps);
    ++fixations_;
    const int regions = size_ * size_;
    last_visit_[best.region.y * size_ + best.region.x] = fixations_;
    T_.at<float>(best.region) = 0;
    if (cv::countNonZero(T_) == 0) {  // every region visited: a new round, but not here again at once
        T_.setTo(1);
        T_.at<float>(best.region) = 0;
    }
    for (int r = 0; r < regions; ++r) {
        const long since = last_visit_[r] < 0 ? regions : fixations_ - last_visit_[r];
        E_.at<float>(r / size_, r % size_) = std::min(1.0f, static_cast<float>(since) / static_cast<float>(regions));
    }
    centre_ = best.position;
    return best;
}

}  // namespace saccade
