// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The fixation metrics (src/fixation_metrics.cpp): analytic cases, and small examples worked by
// hand for each metric, with points and with a density.
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "saccade/error.hpp"
#include "saccade/fixation_metrics.hpp"

namespace saccade {
namespace {

// The worked example: map m = [1 2; 3 4] (row-major), density D = [0 1; 1 2].
const cv::Mat map = (cv::Mat_<float>(2, 2) << 1, 2, 3, 4);
const cv::Mat density = (cv::Mat_<float>(2, 2) << 0, 1, 1, 2);

Fixations with_density(const cv::Mat& d) { return {d.size(), {}, d}; }
Fixations with_points(cv::Size size, std::vector<cv::Point> points) { return {size, std::move(points), {}}; }

TEST(FixationMetrics, AMapEqualToTheDensityScoresPerfectly) {
    cv::Mat d(30, 40, CV_32F);
    cv::randu(d, 0, 1);
    cv::GaussianBlur(d, d, {0, 0}, 3);
    EXPECT_NEAR(cc(d, d), 1.0, 1e-12);
    EXPECT_NEAR(sim(d, d), 1.0, 1e-12);
    EXPECT_NEAR(kl(d, d), 0.0, 1e-12);
}

TEST(FixationMetrics, AConstantMapIsAtChance) {
    const cv::Mat constant(2, 2, CV_32F, cv::Scalar(0.7));
    EXPECT_DOUBLE_EQ(auc_judd(constant, with_density(density)), 0.5);
    EXPECT_DOUBLE_EQ(auc_judd(constant, with_points({2, 2}, {{1, 0}})), 0.5);
    EXPECT_DOUBLE_EQ(nss(constant, with_density(density)), 0.0);
    EXPECT_DOUBLE_EQ(nss(constant, with_points({2, 2}, {{1, 0}})), 0.0);
    EXPECT_DOUBLE_EQ(cc(constant, density), 0.0);
}

// Density: every pixel a positive of weight D and a negative of weight 1, ties half. Positives
// 2 (w 1), 3 (w 1), 4 (w 2) against negatives 1, 2, 3, 4: (1.5 + 2.5 + 2·3.5) / (4·4) = 11/16.
TEST(FixationMetrics, AucJuddOfTheWorkedExampleWithADensity) {
    EXPECT_DOUBLE_EQ(auc_judd(map, with_density(density)), 11.0 / 16.0);
}

// Points at the pixels of values 2 and 4: (1.5 + 3.5) / (2·4).
TEST(FixationMetrics, AucJuddOfTheWorkedExampleWithPoints) {
    EXPECT_DOUBLE_EQ(auc_judd(map, with_points({2, 2}, {{1, 0}, {1, 1}})), 5.0 / 8.0);
}

// z = (m − 2.5)/√1.25 (the population deviation): density Σ D z / Σ D = 3 / (4 √1.25);
// points (−0.5 + 1.5) / (2 √1.25).
TEST(FixationMetrics, NssOfTheWorkedExample) {
    EXPECT_NEAR(nss(map, with_density(density)), 3.0 / (4.0 * std::sqrt(1.25)), 1e-12);
    EXPECT_NEAR(nss(map, with_points({2, 2}, {{1, 0}, {1, 1}})), 1.0 / (2.0 * std::sqrt(1.25)), 1e-12);
}

// cov = ((−1.5)(−1) + (1.5)(1)) / 4 = 0.75, σ_m = √1.25, σ_D = √0.5.
TEST(FixationMetrics, CcOfTheWorkedExample) {
    EXPECT_NEAR(cc(map, density), 0.75 / std::sqrt(1.25 * 0.5), 1e-12);
}

// P = m / 10, Q = D / 4: KL = ¼ ln(¼/0.2) + ¼ ln(¼/0.3) + ½ ln(½/0.4).
TEST(FixationMetrics, KlOfTheWorkedExample) {
    EXPECT_NEAR(kl(map, density), 0.25 * std::log(1.25) + 0.25 * std::log(0.25 / 0.3) + 0.5 * std::log(1.25), 1e-12);
}

// m to [0, 1] and sum 1: [0, 1/6, 1/3, 1/2]; D likewise: [0, ¼, ¼, ½]; Σ min = 1/6 + ¼ + ½.
TEST(FixationMetrics, SimOfTheWorkedExample) {
    EXPECT_NEAR(sim(map, density), 1.0 / 6.0 + 0.25 + 0.5, 1e-12);
}

// Image A's fixation is at its value 4; B's at (0, 1), which lands on A's (0, 1), value 3:
// every negative is below the positive. B fixating (1, 1) too makes the one negative a tie.
TEST(FixationMetrics, ShuffledAucTakesItsNegativesFromTheOtherImages) {
    const Fixations a = with_points({2, 2}, {{1, 1}});
    const ShuffledNegatives above({a, with_points({4, 4}, {{0, 2}})});
    EXPECT_DOUBLE_EQ(shuffled_auc(map, a, above.of(a)), 1.0);
    const ShuffledNegatives tie({a, with_points({2, 2}, {{1, 1}})});
    EXPECT_DOUBLE_EQ(shuffled_auc(map, a, tie.of(a)), 0.5);
}

// With densities: A's density at value 4 (weight 1), B's spread over values 1 and 3 (¼ and ¾):
// ¼ · 1 + ¾ · 1 = 1 for A; for B, positives 1 (¼) and 3 (¾) against A's negative 4: 0.
TEST(FixationMetrics, ShuffledAucWithDensitiesWeightsTheOtherImagesDensity) {
    const Fixations a = with_density((cv::Mat_<float>(2, 2) << 0, 0, 0, 1));
    const Fixations b = with_density((cv::Mat_<float>(2, 2) << 1, 0, 3, 0));
    const ShuffledNegatives negatives({a, b}, 2);
    EXPECT_DOUBLE_EQ(shuffled_auc(map, a, negatives.of(a)), 1.0);
    EXPECT_DOUBLE_EQ(shuffled_auc(map, b, negatives.of(b)), 0.0);
}

TEST(FixationMetrics, ShuffledAucNeedsAnotherImage) {
    const Fixations a = with_points({2, 2}, {{1, 1}});
    EXPECT_TRUE(ShuffledNegatives({a}).of(a).empty());
    EXPECT_FALSE(score(map, a).shuffled_auc.has_value());
}

TEST(FixationMetrics, ScoreGivesTheDistributionMetricsOnlyWithADensity) {
    const Scores points = score(map, with_points({2, 2}, {{1, 0}, {1, 1}}));
    EXPECT_DOUBLE_EQ(*points.auc_judd, 5.0 / 8.0);
    EXPECT_FALSE(points.cc || points.kl || points.sim);
    const Scores both = score(map, {{2, 2}, {{1, 0}, {1, 1}}, density});
    EXPECT_DOUBLE_EQ(*both.auc_judd, 5.0 / 8.0);  // points, where there are points
    EXPECT_NEAR(*both.cc, 0.75 / std::sqrt(1.25 * 0.5), 1e-12);
}

TEST(FixationMetrics, ScoreResizesTheMapToTheFixations) {
    const cv::Mat small = (cv::Mat_<float>(1, 2) << 0, 1);
    const Scores s = score(small, with_points({8, 4}, {{7, 2}}));
    EXPECT_GT(*s.auc_judd, 0.8);
}

TEST(FixationMetrics, RefusesBadGroundTruth) {
    EXPECT_THROW(validate(with_points({2, 2}, {{2, 0}})), Error);
    EXPECT_THROW(validate(with_density((cv::Mat_<float>(1, 2) << -1, 2))), Error);
    EXPECT_THROW(validate(with_density(cv::Mat::zeros(2, 2, CV_32F))), Error);
    EXPECT_THROW(validate(Fixations{{2, 2}, {}, {}}), Error);
    EXPECT_THROW(score((cv::Mat_<float>(1, 2) << 0, NAN), with_points({2, 1}, {{0, 0}})), Error);
}

}  // namespace
}  // namespace saccade
