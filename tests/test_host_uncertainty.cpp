// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The observation uncertainty: the Gaussian KL against known values and a Monte-Carlo
// estimate, and its course along a Kalman track (falls for a still target, rises at a jump).
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include "saccade/attention/host_config.hpp"
#include "saccade/attention/observation_uncertainty.hpp"
#include "saccade/error.hpp"
#include "saccade/attention/tracker.hpp"

namespace saccade {
namespace {

Gaussian gaussian_1d(double mean, double variance) {
    return {Eigen::VectorXd::Constant(1, mean), Eigen::MatrixXd::Constant(1, 1, variance)};
}

// A random symmetric positive definite matrix: A·Aᵀ plus a floor on the eigenvalues.
Eigen::MatrixXd random_covariance(int k, std::mt19937& rng) {
    std::normal_distribution<double> normal;
    Eigen::MatrixXd a(k, k);
    for (double& x : a.reshaped()) x = normal(rng);
    return a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(k, k);
}

// ln p(x) for N(μ, Σ) by the textbook formula (inverse and determinant), not by the Cholesky
// route of the code under test.
double log_density(const Gaussian& p, const Eigen::VectorXd& x) {
    const Eigen::VectorXd d = x - p.mean;
    const double k = static_cast<double>(x.size());
    return -0.5 * (k * std::log(2 * std::numbers::pi) + std::log(p.covariance.determinant()) +
                   d.dot(p.covariance.inverse() * d));
}

TEST(UncertaintyKl, OneDimensionalValuesByHandInBitsAndOrdered) {
    // KL(N(0,1) ‖ N(1,1)) = ½ nat; KL(N(0,1) ‖ N(0,4)) = ½(¼ − 1 + ln 4); the reverse ½(4 − 1 − ln 4).
    EXPECT_NEAR(kl_divergence_bits(gaussian_1d(0, 1), gaussian_1d(1, 1)), 0.5 / std::numbers::ln2, 1e-12);
    EXPECT_NEAR(kl_divergence_bits(gaussian_1d(0, 1), gaussian_1d(0, 4)),
                0.5 * (0.25 - 1 + std::log(4.0)) / std::numbers::ln2, 1e-12);
    EXPECT_NEAR(kl_divergence_bits(gaussian_1d(0, 4), gaussian_1d(0, 1)),
                0.5 * (4 - 1 - std::log(4.0)) / std::numbers::ln2, 1e-12);
    EXPECT_EQ(kl_divergence_bits(gaussian_1d(3, 2), gaussian_1d(3, 2)), 0.0);
}

TEST(UncertaintyKl, MatchesMonteCarloEstimateInFourDimensions) {
    std::mt19937 rng(7);
    const int k = 4;
    const Gaussian p0{Eigen::Vector4d(1, -2, 0.5, 3), random_covariance(k, rng)};
    const Gaussian p1{Eigen::Vector4d(0, -1, 1.5, 2), random_covariance(k, rng)};

    // KL(p0 ‖ p1) = E_{x∼p0}[ln p0(x) − ln p1(x)]: the sample mean, within 4 standard errors.
    const Eigen::MatrixXd l0 = p0.covariance.llt().matrixL();
    std::normal_distribution<double> normal;
    const int samples = 200000;
    double sum = 0, sum_sq = 0;
    for (int i = 0; i < samples; ++i) {
        Eigen::VectorXd e(k);
        for (double& x : e) x = normal(rng);
        const Eigen::VectorXd x = p0.mean + l0 * e;
        const double log_ratio = (log_density(p0, x) - log_density(p1, x)) / std::numbers::ln2;
        sum += log_ratio;
        sum_sq += log_ratio * log_ratio;
    }
    const double mean = sum / samples;
    const double standard_error = std::sqrt((sum_sq / samples - mean * mean) / samples);
    const double kl = kl_divergence_bits(p0, p1);
    EXPECT_GT(kl, 1.0);  // far from 0, so that the comparison tells something
    EXPECT_NEAR(kl, mean, 4 * standard_error);
    EXPECT_LT(standard_error, 0.02 * kl);
}

TEST(UncertaintyKl, RejectsDimensionMismatchAndIndefiniteCovariance) {
    const Gaussian two{Eigen::Vector2d(0, 0), Eigen::Matrix2d::Identity()};
    EXPECT_THROW(kl_divergence_bits(two, gaussian_1d(0, 1)), Error);
    EXPECT_THROW(kl_divergence_bits(gaussian_1d(0, -1), gaussian_1d(0, 1)), Error);
    EXPECT_THROW(kl_divergence_bits(gaussian_1d(0, 1), gaussian_1d(0, 0)), Error);
}

// A detector's box of a target: (x, y, scale) in pixels, with Gaussian noise of σ pixels.
class NoisyDetector {
public:
    explicit NoisyDetector(double sigma) : noise_(0, sigma) {}
    Eigen::VectorXd operator()(const Eigen::Vector3d& truth) {
        return truth + Eigen::Vector3d(noise_(rng_), noise_(rng_), noise_(rng_));
    }

private:
    std::mt19937 rng_{42};
    std::normal_distribution<double> noise_;
};

constexpr double threshold = 0.12;  // bits, the paper's

// Frames until the uncertainty first falls below the threshold, observing `truth(frame)`.
template <class Truth>
int frames_to_certainty(Tracker& tracker, NoisyDetector& detect, Truth truth, int limit) {
    for (int frame = 0; frame < limit; ++frame)
        if (tracker.observe(detect(truth(frame))) < threshold) return frame;
    return limit;
}

// The first detection updates the stated prior N([z; 0], diag(σ_p0², σ_v0²)): its mean stays,
// each position axis's variance falls from σ_p0² to σ_p0²σ_m²/(σ_p0² + σ_m²), and the KL is that
// of three such 1-D Gaussians. The second view also tells the velocity and informs more.
TEST(KalmanTracker, FirstObservationIsTheKlFromTheStatedPriorAndTheSecondInformsMore) {
    const KalmanConfig config;
    Tracker tracker(config);
    EXPECT_FALSE(tracker.tracking());
    EXPECT_THROW(tracker.belief(), Error);
    const Eigen::Vector3d z(320, 240, 48);
    const double first = tracker.observe(z);
    const double p0 = double(config.initial_position_sigma) * config.initial_position_sigma;
    const double r = double(config.measurement_sigma) * config.measurement_sigma;
    const double p1 = p0 * r / (p0 + r);
    const double expected = 3 * 0.5 * (p1 / p0 - 1 + std::log(p0 / p1)) / std::numbers::ln2;
    EXPECT_NEAR(first, expected, 1e-9 * expected);
    EXPECT_TRUE(tracker.tracking());
    EXPECT_EQ(tracker.belief().mean.size(), 6);  // position and velocity
    EXPECT_NEAR(tracker.belief().covariance(0, 0), p1, 1e-9 * p1);
    const double second = tracker.observe(z);
    EXPECT_GT(second, first) << "the rise of Fig. 8";
    EXPECT_LT(tracker.observe(z), second) << "and the fall";
    EXPECT_THROW(tracker.observe(Eigen::Vector2d(320, 240)), Error);
}

// The detector's own covariance is used where it gives one: a less precise view informs less.
TEST(KalmanTracker, AMeasurementsCovarianceWeighsIt) {
    Tracker precise(KalmanConfig{}), coarse(KalmanConfig{});
    const Eigen::Vector3d z(320, 240, 48);
    const double a = precise.observe(z, Eigen::Matrix3d::Identity());
    const double b = coarse.observe(z, 9 * Eigen::Matrix3d::Identity());
    EXPECT_GT(a, b);
    EXPECT_LT(precise.belief().covariance(0, 0), coarse.belief().covariance(0, 0));
    EXPECT_THROW(precise.observe(z, Eigen::Matrix2d::Identity()), Error);
}

TEST(KalmanTracker, StillTargetFallsBelowThresholdWithinBoundedFrames) {
    Tracker tracker(KalmanConfig{});
    NoisyDetector detect(KalmanConfig{}.measurement_sigma);
    const Eigen::Vector3d target(320, 240, 48);
    const int frames = frames_to_certainty(tracker, detect, [&](int) { return target; }, 100);
    // Not at once: the first views are informative (the paper needed 35 frames).
    EXPECT_GT(frames, 3);
    EXPECT_LE(frames, 60);
    // Settled, the views add less than the threshold on average and in most frames.
    for (int i = frames; i < 100; ++i) tracker.observe(detect(target));
    const int settled = 200;
    int certain = 0;
    double mean = 0;
    for (int i = 0; i < settled; ++i) {
        const double bits = tracker.observe(detect(target));
        certain += bits < threshold;
        mean += bits / settled;
    }
    EXPECT_LT(mean, threshold);
    EXPECT_GE(certain, settled * 3 / 4);
    EXPECT_LT((tracker.belief().mean.head(3) - target).norm(), 1.0);
}

// The mean uncertainty of `frames` more views of a still target.
double mean_bits(Tracker& tracker, NoisyDetector& detect, const Eigen::Vector3d& target, int frames) {
    double mean = 0;
    for (int i = 0; i < frames; ++i) mean += tracker.observe(detect(target)) / frames;
    return mean;
}

TEST(KalmanTracker, JumpOfTheTargetRaisesUncertainty) {
    Tracker tracker(KalmanConfig{});
    NoisyDetector detect(KalmanConfig{}.measurement_sigma);
    const Eigen::Vector3d target(320, 240, 48);
    for (int i = 0; i < 100; ++i) tracker.observe(detect(target));
    const double before = mean_bits(tracker, detect, target, 50);
    const double at_jump = tracker.observe(detect(target + Eigen::Vector3d(30, 0, 0)));
    EXPECT_LT(before, threshold);
    EXPECT_GT(at_jump, 10 * threshold);
}

TEST(KalmanTracker, ConstantVelocityTargetBecomesCertainAndItsVelocityKnown) {
    Tracker tracker(KalmanConfig{});
    NoisyDetector detect(KalmanConfig{}.measurement_sigma);
    const Eigen::Vector3d start(100, 240, 48), velocity(3, -1, 0.2);  // pixels a frame
    const auto truth = [&](int frame) { return Eigen::Vector3d(start + frame * velocity); };
    const int frames = frames_to_certainty(tracker, detect, truth, 100);
    EXPECT_LE(frames, 60);
    for (int frame = frames + 1; frame < 150; ++frame) tracker.observe(detect(truth(frame)));
    EXPECT_LT((tracker.belief().mean.tail(3) - velocity).norm(), 0.3);
}

TEST(KalmanTracker, CoastingWidensTheBeliefSoTheNextViewInformsMore) {
    Tracker tracker(KalmanConfig{});
    NoisyDetector detect(KalmanConfig{}.measurement_sigma);
    const Eigen::Vector3d target(320, 240, 48);
    tracker.coast();  // before the first detection: nothing to predict
    EXPECT_FALSE(tracker.tracking());
    for (int i = 0; i < 100; ++i) tracker.observe(detect(target));
    const double seen = mean_bits(tracker, detect, target, 50);
    const double variance = tracker.belief().covariance(0, 0);
    for (int i = 0; i < 60; ++i) tracker.coast();  // occluded for two seconds
    EXPECT_GT(tracker.belief().covariance(0, 0), 4 * variance);
    const double after_gap = tracker.observe(detect(target));
    EXPECT_GT(after_gap, 2 * seen);
    EXPECT_GT(after_gap, threshold);
    tracker.reset();
    EXPECT_FALSE(tracker.tracking());
}

}  // namespace
}  // namespace saccade
