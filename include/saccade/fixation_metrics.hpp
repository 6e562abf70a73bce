// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// How well a saliency map predicts where people look: the metrics of Bylinskii, Judd, Oliva,
// Torralba and Durand, "What do different evaluation metrics tell us about saliency models?"
// (TPAMI 2019), as the MIT/Tübingen benchmark computes them. docs/evaluation.md has the
// definitions and the conventions (density weighting, ties, the shuffled negatives).
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// The human fixations on one image: the fixated pixels, or a fixation density, or both.
struct Fixations {
    cv::Size size;                  // the image's
    std::vector<cv::Point> points;  // fixated pixels, inside `size`; one entry per fixation
    cv::Mat density;                // one channel (8-bit, 16-bit or float), ≥ 0, of `size`; or empty

    // Each pixel's weight as a positive of the ROC and in NSS: its fixation count where there are
    // points, else its density. CV_64F of `size`.
    cv::Mat positives() const;
};

// Throws saccade::Error when the fixations are empty, outside the image, of another size than
// `size`, or when the density is negative, not finite or all zero.
void validate(const Fixations& fixations);

// One image's scores; a metric that its ground truth cannot give is empty (CC, KL and SIM need
// a density, shuffled AUC other images).
struct Scores {
    std::optional<double> auc_judd, shuffled_auc, nss, cc, kl, sim;
};

// The negatives of shuffled AUC: for each image, the other images' fixations, each image's
// normalised to weigh 1, brought to this image by their position relative to the image's extent:
// their points where they have points, else their densities (summed on a grid of `grid` × `grid`
// cells over the extent, far finer than the densities' blur, then resized bilinearly). This is
// the expectation over every draw of negatives, so it needs no seed: the figure is the same in
// every run.
class ShuffledNegatives {
public:
    explicit ShuffledNegatives(const std::vector<Fixations>& images, int grid = 256);
    // The negatives of `image`, which must be one of the images given: a CV_64F weight per pixel
    // of image.size; empty when fewer than two images were given.
    cv::Mat of(const Fixations& image) const;

private:
    int images_ = 0, grid_;
    cv::Mat densities_;  // the densities of the images without points, each summing to 1, on the grid
    struct Point {
        cv::Point2d at;  // ((x + 0.5)/width, (y + 0.5)/height)
        double weight;   // 1 / the image's number of points
    };
    std::vector<Point> points_;  // those of every image with points
};

// Every metric of one map against one image's fixations. `map`: one channel, any depth, any size
// (bilinearly resized to the fixations' size first). `negatives`: ShuffledNegatives::of, or empty.
Scores score(const cv::Mat& map, const Fixations& fixations, const cv::Mat& negatives = {});

// The metrics one at a time, on a map already at the fixations' size (CV_32F or CV_64F).
// Area under the ROC curve: positives weighted as Fixations::positives, every pixel a negative of
// weight 1, ties counted half.
double auc_judd(const cv::Mat& map, const Fixations& fixations);
// The same with the given negatives' weights (ShuffledNegatives::of).
double shuffled_auc(const cv::Mat& map, const Fixations& fixations, const cv::Mat& negatives);
// Normalised scanpath saliency: the map's z-score averaged over the positives' weights (0 for a
// constant map).
double nss(const cv::Mat& map, const Fixations& fixations);
// Pearson's correlation with the density (0 when either is constant).
double cc(const cv::Mat& map, const cv::Mat& density);
// KL(density ‖ map), both normalised to sum 1, in nats, with the benchmark's ε = 2.2e-16.
double kl(const cv::Mat& map, const cv::Mat& density);
// Histogram intersection of the two, each scaled to [0, 1] and then to sum 1.
double sim(const cv::Mat& map, const cv::Mat& density);

}  // namespace saccade
