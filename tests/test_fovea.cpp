// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The goncalves model on the CPU: the fovea's geometry and sampling, each Gaussian-derivative
// filter against its analytic response, motion, and the checks of the caller's inputs.
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "cpu/fovea_passes.hpp"
#include "goncalves_test_support.hpp"
#include "pipeline_checks.hpp"
#include "saccade/saccade.hpp"

namespace saccade {
namespace {

using test::error_of;
using test::goncalves_config;

cv::Mat random_frame(cv::Size size, int seed) {
    cv::Mat frame(size, CV_8UC3);
    cv::RNG rng(seed);
    rng.fill(frame, cv::RNG::UNIFORM, 0, 256);
    return frame;
}

TEST(FoveaGeometry, LevelsShrinkFromTheWholeImageToAnUnsampledWindowAroundTheCentre) {
    const GoncalvesConfig config;
    const auto windows = fovea_windows({640, 480}, {320, 240}, config);
    ASSERT_EQ(windows.size(), 4u);
    EXPECT_EQ(windows[0], cv::Rect(0, 0, 640, 480));
    EXPECT_EQ(windows[3], cv::Rect(312, 232, 16, 16));  // one pixel a cell
    // Geometric steps: 640·(16/640)^(k/3) and 480·(16/480)^(k/3), rounded.
    EXPECT_EQ(windows[1].size(), cv::Size(187, 154));
    EXPECT_EQ(windows[2].size(), cv::Size(55, 50));
    for (int k = 1; k < 4; ++k) {
        EXPECT_EQ(windows[k] & windows[k - 1], windows[k]) << "level " << k << " inside level " << k - 1;
        const cv::Point2f middle(windows[k].x + 0.5f * windows[k].width, windows[k].y + 0.5f * windows[k].height);
        EXPECT_LE(cv::norm(middle - cv::Point2f(320, 240)), 0.75) << "level " << k << " centred";
    }
}

TEST(FoveaGeometry, AMovedCentreMovesTheWindowsAndTheyStayInsideTheImage) {
    const GoncalvesConfig config;
    const auto windows = fovea_windows({640, 480}, {100, 400}, config);
    EXPECT_EQ(windows[0], cv::Rect(0, 0, 640, 480));
    EXPECT_EQ(windows[3], cv::Rect(92, 392, 16, 16));
    const auto corner = fovea_windows({640, 480}, {3, 478}, config);
    EXPECT_EQ(corner[1], cv::Rect(0, 480 - 154, 187, 154));  // shifted inside, not cut
    EXPECT_EQ(corner[3], cv::Rect(0, 464, 16, 16));
    for (const cv::Rect& w : corner) EXPECT_EQ(w & cv::Rect(0, 0, 640, 480), w);
}

TEST(FoveaGeometry, EveryLevelIsSizeBySizeAndTheCellsTileTheWindow) {
    GoncalvesConfig config;
    config.levels = 3;
    config.size = 8;
    const auto windows = fovea_windows({333, 257}, {200, 100}, config);
    for (const cv::Rect& w : windows) {
        EXPECT_EQ(cell_start(w.x, w.width, 8, 0), w.x);
        EXPECT_EQ(cell_start(w.x, w.width, 8, 8), w.x + w.width);
        for (int i = 0; i < 8; ++i) EXPECT_GE(cell_start(w.x, w.width, 8, i + 1) - cell_start(w.x, w.width, 8, i), 1);
    }
    cv::Mat F;
    cpu::fovea(random_frame({333, 257}, 1), windows, 8, F);
    EXPECT_EQ(F.size(), cv::Size(8, 24));
}

TEST(FoveaSampling, CoarsestLevelIsTheBlockMeanAndFinestTheUnsampledPixels) {
    const cv::Mat frame = random_frame({640, 480}, 2);
    cv::Mat F;
    cv::Mat frame_float, sum;
    frame.convertTo(frame_float, CV_32F);
    cv::transform(frame_float, sum, cv::Matx13f(1.0f / 765, 1.0f / 765, 1.0f / 765));
    const auto windows = fovea_windows(frame.size(), {400, 100}, GoncalvesConfig{});
    cpu::fovea(frame, windows, 16, F);
    cv::Mat block_means;
    cv::resize(sum, block_means, {16, 16}, 0, 0, cv::INTER_AREA);  // 40 × 30 blocks, exact means
    EXPECT_LE(cv::norm(F.rowRange(0, 16), block_means, cv::NORM_INF), 1e-5);
    EXPECT_LE(cv::norm(F.rowRange(48, 64), sum(windows[3]), cv::NORM_INF), 1e-6);
}

// A grating cos(ω·x + φ) along one axis of one 16 × 16 level.
cv::Mat grating(double omega, double phi, cpu::Axis axis) {
    cv::Mat level(16, 16, CV_32F);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) level.at<float>(y, x) = static_cast<float>(std::cos(omega * (axis == cpu::Axis::x ? x : y) + phi));
    return level;
}

// The continuous response of order k along the grating, ω^k·exp(−σ²ω²/2)·cos(ωt + φ + kπ/2);
// across it, the smoothed grating for order 0 and nothing for orders 1 and 2.
TEST(GaussianDerivatives, EachFilterMatchesItsAnalyticResponseOnAGrating) {
    GoncalvesConfig config;
    const model::DerivativeKernels kernels = model::make_derivative_kernels(config);
    const double sigma = config.sigma, omega = 2 * std::numbers::pi / 7, phi = 0.4;
    const double damping = std::exp(-0.5 * sigma * sigma * omega * omega);
    const int r = kernels.radius;
    for (const cpu::Axis along : {cpu::Axis::x, cpu::Axis::y})
        for (const cpu::Axis d : {cpu::Axis::x, cpu::Axis::y})
            for (int k = 0; k <= 2; ++k) {
                cv::Mat response;
                cpu::gaussian_derivative(grating(omega, phi, along), kernels, k, d, response);
                const double amplitude = std::pow(omega, k) * damping;
                double worst = 0;
                for (int y = r; y < 16 - r; ++y)  // the border reflects
                    for (int x = r; x < 16 - r; ++x) {
                        const int t = along == cpu::Axis::x ? x : y;
                        const double expected = along == d      ? amplitude * std::cos(omega * t + phi + k * std::numbers::pi / 2)
                                                : k == 0        ? damping * std::cos(omega * t + phi)
                                                                : 0.0;
                        worst = std::max(worst, std::abs(response.at<float>(y, x) - expected));
                    }
                // The sampled kernels, truncated at 4σ, against the continuous Gaussian: 1 % of the amplitude.
                EXPECT_LE(worst, 0.01 * amplitude) << "order " << k << (d == cpu::Axis::x ? " along x" : " along y")
                                                   << " of a grating along " << (along == cpu::Axis::x ? "x" : "y");
            }
}

TEST(GaussianDerivatives, ExactOnPolynomials) {
    const model::DerivativeKernels kernels = model::make_derivative_kernels(GoncalvesConfig{});
    cv::Mat ramp(16, 16, CV_32F), parabola(16, 16, CV_32F), out;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            ramp.at<float>(y, x) = 0.5f * static_cast<float>(y);
            parabola.at<float>(y, x) = 0.5f * static_cast<float>(x * x);
        }
    const int r = kernels.radius, side = 16 - 2 * r;
    const cv::Rect interior(r, r, side, side);  // the border reflects
    cpu::gaussian_derivative(ramp, kernels, 1, cpu::Axis::y, out);
    EXPECT_LE(cv::norm(out(interior), cv::Mat(side, side, CV_32F, 0.5f), cv::NORM_INF), 1e-5);
    cpu::gaussian_derivative(parabola, kernels, 2, cpu::Axis::x, out);
    EXPECT_LE(cv::norm(out(interior), cv::Mat(side, side, CV_32F, 1.0f), cv::NORM_INF), 1e-4);
    cpu::gaussian_derivative(parabola, kernels, 1, cpu::Axis::y, out);
    EXPECT_LE(cv::norm(out(interior), cv::NORM_INF), 1e-5);
}

TEST(GaussianDerivatives, EachLevelOfTheStackIsFilteredOnItsOwn) {
    const model::DerivativeKernels kernels = model::make_derivative_kernels(GoncalvesConfig{});
    cv::Mat F(64, 16, CV_32F);
    cv::RNG(4).fill(F, cv::RNG::UNIFORM, 0.0f, 1.0f);
    cpu::DerivativeMaps stack;
    std::array<cv::Mat, 2> scratch;
    cpu::gaussian_derivatives(F, F, 16, kernels, stack, scratch);
    for (int k = 0; k < 4; ++k) {
        cv::Mat gx, gy;
        const cv::Mat level = F.rowRange(16 * k, 16 * (k + 1)).clone();
        cpu::gaussian_derivative(level, kernels, 1, cpu::Axis::x, gx);
        cpu::gaussian_derivative(level, kernels, 1, cpu::Axis::y, gy);
        EXPECT_LE(cv::norm(stack.I1.rowRange(16 * k, 16 * (k + 1)), gx.mul(gx) + gy.mul(gy), cv::NORM_INF), 1e-6) << "level " << k;
    }
}

cv::Mat scene_with_square(cv::Point at) {
    cv::Mat frame(480, 640, CV_8UC3, cv::Scalar(60, 60, 60));
    cv::rectangle(frame, {at.x, at.y, 60, 60}, {230, 230, 230}, cv::FILLED);
    return frame;
}

TEST(Motion, ZeroForAStillSceneAndPeakingOnTheMovingObject) {
    FoveaPipeline pipeline(goncalves_config());
    const FoveaMaps& first = pipeline.process(scene_with_square({100, 300}));
    EXPECT_EQ(cv::countNonZero(first.M), 0) << "no previous frame";
    EXPECT_GT(cv::norm(first.I1, cv::NORM_INF), 0);
    const FoveaMaps& still = pipeline.process(scene_with_square({100, 300}));
    EXPECT_EQ(cv::countNonZero(still.difference), 0);
    EXPECT_EQ(cv::countNonZero(still.M), 0);
    const FoveaMaps& moved = pipeline.process(scene_with_square({130, 300}));
    cv::Point peak;
    double hi = 0;
    cv::minMaxLoc(moved.level(moved.M, 0), nullptr, &hi, nullptr, &peak);
    EXPECT_GT(hi, 0);
    // Level 0 cells are 40 × 30 pixels: the square moved over x 100 … 190, y 300 … 360.
    const cv::Point2f at = cell_centre(moved.windows, 16, 0, peak);
    EXPECT_TRUE(cv::Rect(100 - 40, 300 - 30, 90 + 80, 60 + 60).contains(at)) << at;
    // Away from the object the scene did not change.
    EXPECT_EQ(moved.M.at<float>(2, 14), 0.0f);
}

TEST(Motion, AMovedFoveaHasNoFrameDifference) {
    FoveaPipeline pipeline(goncalves_config());
    pipeline.process(scene_with_square({100, 300}));
    FoveaInputs inputs;
    inputs.centre = cv::Point2f(130, 330);
    const FoveaMaps& maps = pipeline.process(scene_with_square({130, 300}), inputs);
    EXPECT_EQ(cv::countNonZero(maps.M), 0);
    EXPECT_EQ(maps.windows[3], cv::Rect(122, 322, 16, 16));
}

// The CPU backend times the goncalves model's passes as it does the Itti model's, and the maps
// say which frame they come from.
TEST(FoveaPipeline, ReportsTheWallTimeOfEveryPassAndTheFrame) {
    FoveaPipeline pipeline(goncalves_config());
    const cv::Mat frame = scene_with_square({100, 300});
    const FoveaMaps& maps = test::expect_pass_times(pipeline, frame, {"fovea", "gaussian_derivatives", "disparity", "fovea_saliency"});
    EXPECT_EQ(maps.frame_index, 1);
    EXPECT_EQ(maps.input_size, frame.size());
    pipeline.reset();
    EXPECT_EQ(pipeline.process(frame).frame_index, 0);
}

// Sec. 5's low-level weights: W of a region scales the terms of the scene's features (D, I^(k),
// M) in every cell whose centre it holds, on every level; E, P, T and H stay as they are.
TEST(FoveaSaliency, TheLowLevelWeightsScaleTheFeatureTermsOfTheirRegion) {
    FoveaPipeline pipeline(goncalves_config());
    const cv::Mat frame = scene_with_square({100, 300});  // regions x 2 … 4, y 10 … 11 (40 × 30 pixels)
    FoveaInputs inputs;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -4, 0, 1, 0);
    cv::warpAffine(frame, inputs.right, shift, frame.size(), cv::INTER_NEAREST, cv::BORDER_REPLICATE);  // D > 0 on the square
    inputs.centre = cv::Point2f(130, 330);
    inputs.weights = TaskWeights{.D = 1, .I0 = 1, .I1 = 2, .I2 = 1, .M = 1, .E = 0.5f, .P = 1, .T = 2, .H = 3};
    inputs.T = cv::Mat(16, 16, CV_32F, cv::Scalar(1));
    inputs.T.at<float>(11, 3) = 0.25f;
    inputs.H = cv::Mat::zeros(16, 16, CV_32F);
    inputs.H.at<float>(10, 3) = 1;
    const cv::Mat unweighted = pipeline.process(frame, inputs).S.clone();
    inputs.W = cv::Mat(16, 16, CV_32F, cv::Scalar(1));
    inputs.W.at<float>(10, 3) = 0;
    inputs.W.at<float>(11, 3) = 0.5f;
    const FoveaMaps& maps = pipeline.process(frame, inputs);
    const TaskWeights& w = *inputs.weights;
    const cv::Mat rest = w.E * maps.E + w.P * maps.P + w.T * maps.T + w.H * maps.H;
    for (const cv::Point region : {cv::Point(3, 10), cv::Point(3, 11)})
        ASSERT_GT(unweighted.at<float>(region) - rest.at<float>(region), 0.1f) << "the square's features in region " << region;
    ASSERT_GT(cv::norm(maps.D, cv::NORM_INF), 0) << "the stereo pair gives D";
    int scaled = 0;
    for (int k = 0; k < 4; ++k)
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 16; ++x) {
                const float W = inputs.W.at<float>(region_of(maps.windows, 16, k, {x, y}));
                const int row = 16 * k + y;
                EXPECT_EQ(maps.W.at<float>(row, x), W);
                const float features = unweighted.at<float>(row, x) - rest.at<float>(row, x);
                EXPECT_NEAR(maps.S.at<float>(row, x), rest.at<float>(row, x) + W * features, 1e-5f) << "level " << k << ", cell " << x << ", " << y;
                scaled += W < 1;
            }
    EXPECT_GT(scaled, 2) << "the finer levels around the square take the weights too";
}

TEST(FoveaInputsCheck, BadInputsNameWhatIsWrong) {
    FoveaPipeline pipeline(goncalves_config());
    const cv::Mat frame = scene_with_square({10, 10});
    FoveaInputs inputs;
    inputs.H = cv::Mat::zeros(8, 8, CV_32F);
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("fovea input H is 8×8"), std::string::npos);
    inputs.H = cv::Mat::zeros(16, 16, CV_32F);
    inputs.H.at<float>(3, 4) = 0.5f;
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("H(4, 3) = 0.5"), std::string::npos);
    inputs.H = cv::Mat::zeros(16, 16, CV_8U);
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("CV_32F"), std::string::npos);
    inputs.H = cv::Mat();
    inputs.T = cv::Mat(16, 16, CV_32F, 2.0f);
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("fovea input T(0, 0) = 2"), std::string::npos);
    inputs.T = cv::Mat();
    inputs.W = cv::Mat(16, 16, CV_32F, 1.5f);
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("fovea input W(0, 0) = 1.5"), std::string::npos);
    inputs.W = cv::Mat();
    inputs.centre = cv::Point2f(640, 10);
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("fovea centre (640"), std::string::npos);
    inputs.centre.reset();
    inputs.weights = TaskWeights{.I0 = -1};
    EXPECT_NE(error_of([&] { pipeline.process(frame, inputs); }).find("weights"), std::string::npos);
    EXPECT_NE(error_of([&] { pipeline.process(cv::Mat(), {}); }).find("empty"), std::string::npos);
    EXPECT_NE(error_of([&] { pipeline.process(cv::Mat(10, 100, CV_8UC3), {}); }).find("16×16 cells"), std::string::npos);
}

}  // namespace
}  // namespace saccade
