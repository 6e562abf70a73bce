// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The local-surprise pass: the Gamma KL, the printed formula, onsets against static scenes, bits.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "cpu/passes.hpp"
#include "special_functions.hpp"

namespace saccade {
namespace {

double log_gamma_density(double x, double alpha, double beta) {
    return alpha * std::log(beta) + (alpha - 1) * std::log(x) - beta * x - std::lgamma(alpha);
}

// ∫ p₁ ln(p₁/p₀) dx by Simpson's rule in u = ln x, where the integrand is smooth for every α > 0.
double numerical_gamma_kl(double alpha1, double beta1, double alpha0, double beta0) {
    const double lo = std::log(1e-40 / beta1), hi = std::log((alpha1 + 60 * std::sqrt(alpha1) + 60) / beta1);
    const int n = 200000;
    const double h = (hi - lo) / n;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
        const double x = std::exp(lo + i * h);
        const double l1 = log_gamma_density(x, alpha1, beta1), l0 = log_gamma_density(x, alpha0, beta0);
        const double f = std::exp(l1) * x * (l1 - l0);
        sum += f * (i == 0 || i == n ? 1 : (i % 2 ? 4 : 2));
    }
    return sum * h / 3;
}

TEST(GammaKl, ClosedFormMatchesNumericalIntegration) {
    for (double alpha0 : {0.5, 1.0, 2.5, 10.0, 50.0})
        for (double beta0 : {0.5, 1.0, 3.3333})
            for (double d_alpha : {0.1, 1.0, 3.0})
                for (double beta1 : {0.7 * beta0 + 1, 2 * beta0}) {
                    const double alpha1 = alpha0 + d_alpha;
                    const double closed = gamma_kl(alpha1, beta1, alpha0, beta0);
                    const double numeric = numerical_gamma_kl(alpha1, beta1, alpha0, beta0);
                    EXPECT_NEAR(closed, numeric, 1e-6 * std::abs(numeric))
                        << "α=" << alpha0 << " β=" << beta0 << " α′=" << alpha1 << " β′=" << beta1;
                }
}

TEST(GammaKl, DigammaMatchesTheDerivativeOfLogGamma) {
    for (double x : {0.3, 1.0, 1.5, 4.0, 7.5, 60.0}) {
        const double h = 1e-5;
        const double derivative = (std::lgamma(x + h) - std::lgamma(x - h)) / (2 * h);
        EXPECT_NEAR(digamma(x), derivative, 1e-8 * std::max(1.0, std::abs(derivative))) << x;
    }
    EXPECT_NEAR(digamma(1.0), -0.57721566490153286, 1e-13);  // −γ, Euler–Mascheroni
}

TEST(GammaKl, AsPrintedExceedsExactByTheShapeIncrement) {
    for (double alpha0 : {1.0, 1.4, 2.0})
        for (double n : {0.0, 0.3, 1.0}) {
            const double beta0 = 0.7 * 3.3333 + 1, beta1 = 0.7 * beta0 + 1;
            const double exact = gamma_kl(alpha0 + n, beta1, alpha0, beta0);
            EXPECT_NEAR(gamma_kl_as_printed(alpha0 + n, beta1, alpha0, beta0), exact + n, 1e-12);
        }
}

// Two frames through the surprise pass; returns LS of the second.
cv::Mat second_frame_surprise(const cv::Mat& S0, const cv::Mat& S1, const SurpriseConfig& config) {
    cpu::SurpriseState state;
    cv::Mat LS;
    cpu::surprise(S0, config, state, LS);
    EXPECT_EQ(cv::countNonZero(LS), 0) << "the first frame has no surprise";
    cpu::surprise(S1, config, state, LS);
    return LS.clone();
}

// Pixel 0 is static and salient, pixel 1 an onset (0 then 1), pixel 2 never salient.
TEST(Surprise, OnsetIsMoreSurprisingThanAStaticSceneInBits) {
    const cv::Mat S0 = (cv::Mat_<float>(1, 3) << 0.8f, 0.0f, 0.0f);
    const cv::Mat S1 = (cv::Mat_<float>(1, 3) << 0.8f, 0.8f, 0.0f);
    const SurpriseConfig config{.memory = SurpriseMemory::paper};
    const cv::Mat LS = second_frame_surprise(S0, S1, config);
    const float static_pixel = LS.at<float>(0), onset = LS.at<float>(1), empty = LS.at<float>(2);
    EXPECT_GT(onset, static_pixel);
    EXPECT_GT(static_pixel, 0.f);
    EXPECT_NEAR(empty, 0.f, 1e-6) << "B = 1/(1−ξ): no saliency, no surprise";
    const double beta0 = config.xi * config.B + 1, beta1 = config.xi * beta0 + 1;
    const double expected_bits = gamma_kl<double>(config.A + 1, beta1, config.A, beta0) / std::numbers::ln2;
    EXPECT_NEAR(onset, expected_bits, 1e-5 * expected_bits);
}

TEST(Surprise, AsPrintedAddsTheNormalisedSaliencyInNats) {
    const cv::Mat S0 = (cv::Mat_<float>(1, 3) << 1.0f, 0.0f, 0.5f);
    const cv::Mat S1 = (cv::Mat_<float>(1, 3) << 1.0f, 0.5f, 0.25f);
    SurpriseConfig config{.memory = SurpriseMemory::paper};
    const cv::Mat exact = second_frame_surprise(S0, S1, config);
    config.formula = SurpriseFormula::as_printed;
    const cv::Mat printed = second_frame_surprise(S0, S1, config);
    for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(printed.at<float>(i) - exact.at<float>(i), S1.at<float>(i) / std::numbers::ln2, 1e-5);
}

TEST(Surprise, AccumulatedBeliefsStopBeingSurprisedByAStaticScene) {
    SurpriseConfig config;
    config.memory = SurpriseMemory::accumulate;
    const cv::Mat S = (cv::Mat_<float>(1, 2) << 1.0f, 0.4f);
    cpu::SurpriseState state;
    cv::Mat LS;
    cpu::surprise(S, config, state, LS);
    cpu::surprise(S, config, state, LS);
    const float early = LS.at<float>(0);
    for (int frame = 0; frame < 60; ++frame) cpu::surprise(S, config, state, LS);
    EXPECT_GT(early, 0.f);
    EXPECT_LT(LS.at<float>(0), 1e-3f * early);
    // α → A + n/(1 − ξ), β → B = 1/(1 − ξ): the belief's mean tracks n, plus (1 − ξ)·A.
    EXPECT_NEAR(state.alpha.at<float>(0) / state.beta.at<float>(0), 1.0f + (1 - config.xi) * config.A, 1e-3);
    EXPECT_NEAR(state.alpha.at<float>(1) / state.beta.at<float>(1), 0.4f + (1 - config.xi) * config.A, 1e-3);
}

// Accumulate mode forgets towards the prior: a pixel dark for a long time keeps α near A, so a
// flicker of a thousandth of the map's maximum there is no surprise (with α → 0 it would be tens
// of bits), while an object that leaves (an offset) is one.
TEST(Surprise, AccumulatedBeliefsOfADarkPixelStayNearThePriorAndOffsetsAreSurprising) {
    const SurpriseConfig config;  // the default: accumulate
    ASSERT_EQ(config.memory, SurpriseMemory::accumulate);
    const cv::Mat still = (cv::Mat_<float>(1, 3) << 1.0f, 0.0f, 0.5f);
    cpu::SurpriseState state;
    cv::Mat LS;
    for (int frame = 0; frame < 100; ++frame) cpu::surprise(still, config, state, LS);
    EXPECT_NEAR(state.alpha.at<float>(1), config.A, 1e-4);
    const cv::Mat flicker = (cv::Mat_<float>(1, 3) << 1.0f, 0.001f, 0.5f);
    cpu::surprise(flicker, config, state, LS);
    EXPECT_LT(LS.at<float>(1), 0.01f);
    const cv::Mat offset = (cv::Mat_<float>(1, 3) << 1.0f, 0.0f, 0.0f);  // pixel 2's object leaves
    cpu::surprise(offset, config, state, LS);
    EXPECT_GT(LS.at<float>(2), 0.05f);
    EXPECT_GT(LS.at<float>(2), 100 * LS.at<float>(0)) << "pixel 0 stayed";
}

TEST(Surprise, PaperModeForgetsTheBeliefsAtEveryFrame) {
    // Paper mode compares each frame with the one before only: a pixel salient for many frames
    // is as surprising as on the second frame.
    const cv::Mat S = (cv::Mat_<float>(1, 2) << 1.0f, 0.5f);
    cpu::SurpriseState state;
    cv::Mat LS;
    const SurpriseConfig config{.memory = SurpriseMemory::paper};
    cpu::surprise(S, config, state, LS);
    cpu::surprise(S, config, state, LS);
    const cv::Mat second = LS.clone();
    for (int frame = 0; frame < 10; ++frame) cpu::surprise(S, config, state, LS);
    EXPECT_FLOAT_EQ(LS.at<float>(0), second.at<float>(0));
    EXPECT_FLOAT_EQ(LS.at<float>(1), second.at<float>(1));
}

}  // namespace
}  // namespace saccade
