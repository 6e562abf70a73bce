// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Each CPU pass on inputs whose answer is known.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"
#include "model/feature_maps.hpp"
#include "model/map_kernels.hpp"
#include "saccade/saccade.hpp"

namespace saccade {
namespace {

// The pyramid covers the frame: each level's last pixel lies at or beyond the frame's last
// (pixel i of level l at i·2^l); the maps hold the pixels inside it.
TEST(LevelSizes, ThePyramidCoversTheFrameAndTheMapsStayInsideIt) {
    const LevelSizes sizes = level_sizes({640, 480}, 9);
    const std::vector<cv::Size> pyramid{{640, 480}, {321, 241}, {161, 121}, {81, 61}, {41, 31},
                                        {21, 16},   {11, 9},    {6, 5},     {4, 3}};
    const std::vector<cv::Size> maps{{640, 480}, {320, 240}, {160, 120}, {80, 60}, {40, 30},
                                     {20, 15},   {10, 8},    {5, 4},     {3, 2}};
    EXPECT_EQ(sizes.pyramid, pyramid);
    EXPECT_EQ(sizes.maps, maps);
    for (const cv::Size frame : {cv::Size(641, 479), cv::Size(333, 257), cv::Size(259, 194), cv::Size(64, 64)}) {
        const LevelSizes s = level_sizes(frame, 9);
        for (int l = 0; l < 9; ++l) {
            const int step = 1 << l;
            EXPECT_GE((s.pyramid[l].width - 1) * step, frame.width - 1) << frame << " level " << l;
            EXPECT_GE((s.pyramid[l].height - 1) * step, frame.height - 1) << frame << " level " << l;
            EXPECT_LE((s.maps[l].width - 1) * step, frame.width - 1) << frame << " level " << l;
            EXPECT_GT(s.maps[l].width * step, frame.width - 1) << frame << " level " << l;  // every inside pixel
            EXPECT_LE((s.maps[l].height - 1) * step, frame.height - 1) << frame << " level " << l;
            EXPECT_GT(s.maps[l].height * step, frame.height - 1) << frame << " level " << l;
        }
    }
}

TEST(PyrDown, MakesTheSizeAsked) {
    cv::Mat level(480, 640, CV_32FC3, cv::Scalar::all(0.5)), next;
    cpu::pyr_down(level, {321, 241}, next);
    EXPECT_EQ(next.size(), cv::Size(321, 241));
    cpu::pyr_down(level, {320, 240}, next);
    EXPECT_EQ(next.size(), cv::Size(320, 240));
    EXPECT_NEAR(next.at<cv::Vec3f>(100, 100)[1], 0.5f, 1e-6);
}

// An impulse through the blur and decimation gives the [1 4 6 4 1]/16 taps.
TEST(PyrDown, BlurKernelIsBinomialWithReflect101Border) {
    cv::Mat src(16, 16, CV_32F, cv::Scalar(0)), dst;
    src.at<float>(8, 8) = 1;  // even position: lands on dst(4,4) with the centre tap
    cpu::pyr_down(src, {8, 8}, dst);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 4), 6.f / 16 * 6.f / 16);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 5), 6.f / 16 * 1.f / 16);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 3), 6.f / 16 * 1.f / 16);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 6), 0.f);
    src.setTo(0);
    src.at<float>(8, 9) = 1;  // odd position: the two 4/16 taps
    cpu::pyr_down(src, {8, 8}, dst);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 4), 6.f / 16 * 4.f / 16);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 5), 6.f / 16 * 4.f / 16);
    src.setTo(0);
    src.at<float>(8, 1) = 1;  // reflect-101 mirrors column 1 to column −1: 4/16 twice at dst column 0
    cpu::pyr_down(src, {8, 8}, dst);
    EXPECT_FLOAT_EQ(dst.at<float>(4, 0), 6.f / 16 * 8.f / 16);
}

cv::Vec3f channels_of(const cv::Vec3b& bgr, const cv::Vec3b& brightest = {255, 255, 255}) {
    cv::Mat image(1, 2, CV_8UC3), out;
    image.at<cv::Vec3b>(0, 0) = bgr;
    image.at<cv::Vec3b>(0, 1) = brightest;
    cpu::channels(image, ChannelsConfig{}, out);
    return out.at<cv::Vec3f>(0, 0);
}

TEST(Channels, FormulasOnChosenPixels) {
    // Pure red: I = 1/3, r = 3, R = 3, G = B = Y = 0.
    const cv::Vec3f red = channels_of({0, 0, 255});
    EXPECT_FLOAT_EQ(red[0], 1.f / 3);
    EXPECT_FLOAT_EQ(red[1], 3.f);
    EXPECT_FLOAT_EQ(red[2], 0.f);
    // Yellow: r = g = 1.5, R = G = 0.75, B = 0, Y = 1.5 → RG = 0, BY = −1.5.
    const cv::Vec3f yellow = channels_of({0, 255, 255});
    EXPECT_FLOAT_EQ(yellow[0], 2.f / 3);
    EXPECT_NEAR(yellow[1], 0.f, 1e-6);
    EXPECT_FLOAT_EQ(yellow[2], -1.5f);
    // Blue: B = 3, Y = max(0, 0 − 3) = 0 → BY = 3; G = R = 0.
    const cv::Vec3f blue = channels_of({255, 0, 0});
    EXPECT_FLOAT_EQ(blue[2], 3.f);
    EXPECT_FLOAT_EQ(blue[1], 0.f);
    // Grey has no hue.
    const cv::Vec3f grey = channels_of({128, 128, 128});
    EXPECT_NEAR(grey[0], 128.f / 255, 1e-6);
    EXPECT_FLOAT_EQ(grey[1], 0.f);
    EXPECT_FLOAT_EQ(grey[2], 0.f);
}

TEST(Channels, HueIsZeroBelowATenthOfTheBrightestIntensity) {
    const cv::Vec3f dark_red = channels_of({0, 0, 60});  // I = 0.078 < 0.1 · 1
    EXPECT_NEAR(dark_red[0], 60.f / 765, 1e-6);
    EXPECT_FLOAT_EQ(dark_red[1], 0.f);
    const cv::Vec3f same_but_darker_scene = channels_of({0, 0, 60}, {0, 0, 90});  // threshold 0.1 · 90/765
    EXPECT_FLOAT_EQ(same_but_darker_scene[1], 3.f);
}

cv::Mat gaussian_peak(cv::Size size, cv::Point centre, float sigma, float height) {
    cv::Mat map(size, CV_32F);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x) {
            const float d2 = static_cast<float>((x - centre.x) * (x - centre.x) + (y - centre.y) * (y - centre.y));
            map.at<float>(y, x) = height * std::exp(-d2 / (2 * sigma * sigma));
        }
    return map;
}

TEST(Normalize, PromotesOneStrongPeakOverManyEqualPeaks) {
    const cv::Size size(80, 60);
    cv::Mat one = gaussian_peak(size, {40, 30}, 3, 1.0f) + gaussian_peak(size, {10, 10}, 3, 0.05f);
    cv::Mat many(size, CV_32F, cv::Scalar(0));
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 3; ++j) many += gaussian_peak(size, {10 + 20 * i, 10 + 20 * j}, 3, 1.0f);
    cv::Mat n_one, n_many;
    const NormalizeConfig config;
    cpu::normalize(one, one, config, n_one);
    cpu::normalize(many, many, config, n_many);
    double max_one = 0, max_many = 0, min_one = 1;
    cv::minMaxLoc(n_one, &min_one, &max_one);
    cv::minMaxLoc(n_many, nullptr, &max_many);
    EXPECT_NEAR(max_one, config.ceiling, 1e-5);  // the faint peak is under the threshold: m̄ = 0
    EXPECT_NEAR(min_one, 0, 1e-6);
    EXPECT_LT(max_many, 0.01 * max_one);    // m̄ ≈ M: the many equal peaks cancel out
}

TEST(Normalize, WeightsByTheMeanOfTheOtherLocalMaxima) {
    cv::Mat map(20, 20, CV_32F, cv::Scalar(0)), out;
    map.at<float>(5, 5) = 4;  // global maximum → M
    map.at<float>(14, 14) = 2;  // → 0.5 M: m̄ = 0.5, factor (1 − 0.5)² = 0.25
    cpu::normalize(map, map, NormalizeConfig{}, out);
    EXPECT_FLOAT_EQ(out.at<float>(5, 5), 0.25f);
    EXPECT_FLOAT_EQ(out.at<float>(14, 14), 0.125f);
}

TEST(Normalize, ConstantMapBecomesZero) {
    cv::Mat map(10, 10, CV_32F, cv::Scalar(3)), out;
    cpu::normalize(map, map, NormalizeConfig{}, out);
    EXPECT_EQ(cv::countNonZero(out), 0);
    cpu::normalize(map, map, NormalizeConfig{.method = NormalizeMethod::iterative}, out);
    EXPECT_EQ(cv::countNonZero(out), 0);
}

// The maxima N(·) measured on the map at its own level, applied to its reduction.
TEST(Normalize, MeasuresOnOneMapAndAppliesToAnother) {
    cv::Mat measured(20, 20, CV_32F, cv::Scalar(1)), applied(5, 5, CV_32F, cv::Scalar(3)), out;
    measured.at<float>(5, 5) = 5;  // lo 1, hi 5: scale 1/4; one maximum: factor 1
    cpu::normalize(measured, applied, NormalizeConfig{}, out);
    EXPECT_EQ(out.size(), applied.size());
    EXPECT_FLOAT_EQ(out.at<float>(2, 2), 0.5f);
}

// The iterative N(·) (Itti & Koch 2001): a lone peak grows in the competition, a weaker one beside
// it loses its share, and a field of equal peaks ends far below the lone one.
TEST(Normalize, IterativeKeepsALonePeakAndSilencesManyEqualOnes) {
    const cv::Size size(40, 30);
    const NormalizeConfig config{.method = NormalizeMethod::iterative};
    cv::Mat one = gaussian_peak(size, {20, 15}, 1.5f, 1.0f) + gaussian_peak(size, {6, 6}, 1.5f, 0.3f);
    cv::Mat many(size, CV_32F, cv::Scalar(0));
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 4; ++j) many += gaussian_peak(size, {4 + 8 * i, 4 + 7 * j}, 1.5f, 1.0f);
    cv::Mat n_one, n_many;
    cpu::normalize(one, one, config, n_one);
    cpu::normalize(many, many, config, n_many);
    double peak_one = 0, peak_many = 0;
    cv::Point where;
    cv::minMaxLoc(n_one, nullptr, &peak_one, nullptr, &where);
    cv::minMaxLoc(n_many, nullptr, &peak_many);
    EXPECT_EQ(where, cv::Point(20, 15));
    EXPECT_GT(peak_one, 0.5 * config.ceiling);
    EXPECT_GT(peak_one, config.ceiling);                                            // excitation outweighs the little inhibition
    EXPECT_LT(n_one.at<float>(6, 6), 0.5f * 0.3f * static_cast<float>(peak_one));  // 0.3 of the peak before, under half that after
    EXPECT_LT(peak_many, 0.5 * peak_one);
}

// The kernels of the iterative N(·): σ a fraction of the longer side, the reach 3σ, at most half
// the shorter side less one, normalised over −reach … reach.
TEST(Normalize, IterativeKernelsReachAtMostHalfTheMap) {
    const std::vector<float> excitation = model::iterative_kernel({40, 30}, 0.02f);  // σ 0.8: reach 3
    const std::vector<float> inhibition = model::iterative_kernel({40, 30}, 0.25f);  // σ 10: reach 14, not 30
    EXPECT_EQ(excitation.size(), 4u);
    EXPECT_EQ(inhibition.size(), 15u);
    for (const auto& kernel : {excitation, inhibition}) {
        float sum = kernel[0];
        for (std::size_t j = 1; j < kernel.size(); ++j) sum += 2 * kernel[j];
        EXPECT_NEAR(sum, 1.0f, 1e-6);
    }
    EXPECT_NEAR(inhibition[10] / inhibition[0], std::exp(-0.5f), 1e-6);
}

cv::Mat grating(cv::Size size, double theta_degrees, double wavelength) {
    cv::Mat image(size, CV_32F);
    const double t = theta_degrees * CV_PI / 180;
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<float>(y, x) = static_cast<float>(0.5 + 0.5 * std::cos(2 * CV_PI / wavelength * (x * std::cos(t) + y * std::sin(t))));
    return image;
}

TEST(Gabor, RespondsMostToItsOwnOrientationAndNotToUniformLight) {
    const GaborConfig config;
    const auto kernels = model::make_gabor_kernels(config);
    cv::Mat energy, scratch;
    for (int theta = 0; theta < config.orientations; ++theta) {
        std::vector<double> responses;
        for (int other = 0; other < config.orientations; ++other) {
            cpu::gabor(grating({64, 64}, 180.0 * theta / config.orientations, config.wavelength), kernels, other, energy, scratch);
            responses.push_back(cv::mean(energy(cv::Rect(16, 16, 32, 32)))[0]);
        }
        const auto best = std::max_element(responses.begin(), responses.end()) - responses.begin();
        EXPECT_EQ(best, theta) << "grating at " << 180 * theta / config.orientations << "°";
    }
    cpu::gabor(cv::Mat(32, 32, CV_32F, cv::Scalar(0.7)), kernels, 1, energy, scratch);
    double peak = 0;
    cv::minMaxLoc(energy, nullptr, &peak);
    EXPECT_LT(peak, 1e-5);
}

TEST(InterpolateLevel, SamplesAtDyadicPixelCentres) {
    // A ramp s(x) = x one level up: pixel x below samples it at x/2, where pyr_down took it from.
    cv::Mat coarse(1, 4, CV_32F), fine;
    for (int x = 0; x < 4; ++x) coarse.at<float>(0, x) = static_cast<float>(x);
    cpu::interpolate_level(coarse, 1, {7, 2}, fine);  // 7 = 2·(4 − 1) + 1: the covering level reaches the last pixel
    EXPECT_FLOAT_EQ(fine.at<float>(0, 0), 0.f);
    EXPECT_FLOAT_EQ(fine.at<float>(1, 1), 0.5f);
    EXPECT_FLOAT_EQ(fine.at<float>(0, 5), 2.5f);
    EXPECT_FLOAT_EQ(fine.at<float>(0, 6), 3.f);
    cv::Mat down;
    cpu::interpolate_level(fine, -1, {4, 1}, down);  // one level down: pixel x samples fine 2x
    EXPECT_FLOAT_EQ(down.at<float>(0, 1), 1.0f);
    EXPECT_FLOAT_EQ(down.at<float>(0, 3), 3.0f);
}

// The signed difference over the centre's maps, then each feature map's contrast.
TEST(CenterSurround, DifferenceWithTheInterpolatedSurroundAndItsContrasts) {
    cv::Mat center(9, 9, CV_32F, cv::Scalar(0.25)), surround(2, 2, CV_32F, cv::Scalar(1.0)), difference, scratch, out;
    center.at<float>(3, 3) = 2;
    cpu::center_surround(center, surround, 3, {8, 8}, difference, scratch);
    EXPECT_EQ(difference.size(), cv::Size(8, 8));  // the centre's last column and row lie outside the frame
    EXPECT_FLOAT_EQ(difference.at<float>(0, 0), -0.75f);
    EXPECT_FLOAT_EQ(difference.at<float>(3, 3), 1.0f);
    cpu::contrast(difference, 0, Contrast::absolute, out);
    EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.75f);
    cpu::contrast(difference, 0, Contrast::on, out);
    EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.f);
    EXPECT_FLOAT_EQ(out.at<float>(3, 3), 1.f);
    cpu::contrast(difference, 0, Contrast::off, out);
    EXPECT_FLOAT_EQ(out.at<float>(0, 0), 0.75f);
    EXPECT_FLOAT_EQ(out.at<float>(3, 3), 0.f);
}

TEST(CenterSurround, BringsAFeatureMapToTheMapLevelWithTheLowPass) {
    const LevelSizes sizes = level_sizes({64, 64}, 5);
    cv::Mat map(sizes.maps[2], CV_32F, cv::Scalar(0)), out, scratch;
    map.at<float>(8, 8) = 16;  // level 2 → 4: two [1 4 6 4 1]/16 steps, 6·6/256 each
    cpu::to_map_level(map, 2, 4, sizes.maps, out, scratch);
    EXPECT_EQ(out.size(), sizes.maps[4]);
    // Each step: level-3 pixels 3, 4, 5 around the impulse weigh (1·4 + 6·6 + 4·1)/256 into pixel 2.
    EXPECT_NEAR(out.at<float>(2, 2), 16.0 * std::pow(44.0 / 256, 2), 1e-5);
    EXPECT_NEAR(cv::sum(out)[0] * 16, 16.0, 0.5);  // the low-pass keeps the mass (each step divides the count by 4)
    cv::Mat coarse(sizes.maps[4], CV_32F, cv::Scalar(2));
    cpu::to_map_level(coarse, 4, 3, sizes.maps, out, scratch);  // up: bilinear
    EXPECT_EQ(out.size(), sizes.maps[3]);
    EXPECT_FLOAT_EQ(out.at<float>(3, 5), 2.f);
}

TEST(AcrossScaleSum, AddsTheMapsPointByPoint) {
    cv::Mat a(4, 4, CV_32F, cv::Scalar(1)), b(4, 4, CV_32F, cv::Scalar(2)), sum;
    cpu::across_scale_sum({&a, &b}, sum);
    EXPECT_EQ(sum.size(), cv::Size(4, 4));
    EXPECT_FLOAT_EQ(sum.at<float>(2, 1), 3.f);
}

TEST(Saliency, IsTheWeightedMeanOfTheNormalisedConspicuityMaps) {
    std::array<cv::Mat, 3> conspicuity;
    for (int f = 0; f < 3; ++f) {
        conspicuity[f] = cv::Mat(10, 10, CV_32F, cv::Scalar(0));
        conspicuity[f].at<float>(2 + 3 * f, 2) = 1 + f;  // one peak each: N gives M there
    }
    cv::Mat S, scratch;
    cpu::saliency(conspicuity, WeightsConfig{1, 1, 2}, NormalizeConfig{}, 0.0f, S, scratch);
    EXPECT_FLOAT_EQ(S.at<float>(2, 2), 0.25f);
    EXPECT_FLOAT_EQ(S.at<float>(5, 2), 0.25f);
    EXPECT_FLOAT_EQ(S.at<float>(8, 2), 0.5f);
    // With a blur of σ = 0.09 × 10 pixels the peaks spread.
    cpu::saliency(conspicuity, WeightsConfig{1, 1, 2}, NormalizeConfig{}, 0.09f, S, scratch);
    EXPECT_LT(S.at<float>(8, 2), 0.5f);
    EXPECT_GT(S.at<float>(8, 3), 0.0f);
    const std::vector<float> taps = model::saliency_blur_kernel({10, 10}, 0.09f);
    EXPECT_EQ(taps.size(), 4u);  // reach ⌈3σ⌉ = 3
    // Its own peak and, three rows below, the second map's (3 pixels from the border: no reflected tap).
    EXPECT_NEAR(S.at<float>(2, 2), 0.25f * taps[0] * (taps[0] + taps[3]), 1e-6);
}

}  // namespace
}  // namespace saccade

namespace saccade {
namespace {

// gabor() filters in separable form; it must equal the 2-D correlation with the kernels, borders
// (reflect-101) and all, on every level size down to 1×1.
TEST(Gabor, SeparableFormEqualsTheTwoDimensionalKernels) {
    cv::RNG random(7);
    for (const int size : {3, 9, 15})
        for (const int orientations : {4, 6}) {
            const GaborConfig config{.orientations = orientations, .size = size, .sigma = size / 4.5f, .wavelength = 6};
            const auto kernels = model::make_gabor_kernels(config);
            for (const cv::Size image_size : {cv::Size(160, 120), cv::Size(5, 3), cv::Size(2, 1), cv::Size(1, 1)}) {
                cv::Mat image(image_size, CV_32F);
                random.fill(image, cv::RNG::UNIFORM, 0, 1);
                for (int theta = 0; theta < orientations; ++theta) {
                    cv::Mat energy, scratch, even, odd, reference;
                    cpu::gabor(image, kernels, theta, energy, scratch);
                    cv::filter2D(image, even, CV_32F, kernels.even[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
                    cv::filter2D(image, odd, CV_32F, kernels.odd[theta], cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
                    cv::magnitude(even, odd, reference);
                    EXPECT_LT(cv::norm(energy, reference, cv::NORM_INF), 1e-6)
                        << "size " << size << ", θ " << theta << "/" << orientations << ", image " << image_size;
                }
            }
        }
}

}  // namespace
}  // namespace saccade
