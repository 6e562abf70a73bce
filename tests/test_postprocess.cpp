// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The post-processing benchmarks apply to a map (src/postprocess.cpp): blur, centre bias, the
// map over the input frame.
#include <cmath>

#include <gtest/gtest.h>

#include "saccade/error.hpp"
#include "saccade/postprocess.hpp"

namespace saccade {
namespace {

// The second moment of a map's values about its centre of mass along x, in pixels².
double spread_x(const cv::Mat& m) {
    double sum = 0, mean = 0, squares = 0;
    for (int x = 0; x < m.cols; ++x) {
        const double w = cv::sum(m.col(x))[0];
        sum += w;
        mean += w * x;
    }
    mean /= sum;
    for (int x = 0; x < m.cols; ++x) squares += cv::sum(m.col(x))[0] * (x - mean) * (x - mean);
    return squares / sum;
}

TEST(Postprocess, NothingAskedLeavesTheMapAsItIs) {
    cv::Mat map(12, 16, CV_8U);
    cv::randu(map, 0, 255);
    const cv::Mat out = postprocess(map, {});
    EXPECT_EQ(out.type(), CV_32F);
    EXPECT_EQ(cv::norm(out, cv::Mat_<float>(map), cv::NORM_INF), 0.0);
}

// σ = blur × the map's width: a point becomes a Gaussian of that variance.
TEST(Postprocess, BlurIsAGaussianOfTheGivenFractionOfTheWidth) {
    cv::Mat point(101, 201, CV_32F, cv::Scalar(0));
    point.at<float>(50, 100) = 1;
    const cv::Mat out = postprocess(point, {.blur = 0.05});
    const double sigma = 0.05 * 201;
    EXPECT_NEAR(spread_x(out), sigma * sigma, 0.02 * sigma * sigma);
    EXPECT_NEAR(cv::sum(out)[0], 1.0, 1e-4);
}

TEST(Postprocess, CenterBiasMixesTheMapScaledToItsPeakWithTheCentredGaussian) {
    cv::Mat map(30, 40, CV_32F, cv::Scalar(0));
    map.at<float>(3, 5) = 4;  // peak 4: scaled to 1
    const cv::Mat prior = center_bias_prior(map.size());
    double low = 0, high = 0;
    cv::minMaxLoc(prior, &low, &high);
    EXPECT_NEAR(high, 1.0, 0.01);
    EXPECT_NEAR(prior.at<float>(0, 0), std::exp(-0.5 * (std::pow(19.5 / 10, 2) + std::pow(14.5 / 7.5, 2))), 1e-6);
    const cv::Mat out = postprocess(map, {.center_bias = 0.25});
    EXPECT_NEAR(out.at<float>(3, 5), 0.75 + 0.25 * prior.at<float>(3, 5), 1e-6);
    EXPECT_NEAR(out.at<float>(15, 20), 0.25 * prior.at<float>(15, 20), 1e-6);
    EXPECT_EQ(cv::norm(postprocess(map, {.center_bias = 1}), prior, cv::NORM_INF), 0.0);
}

TEST(Postprocess, RefusesAStepOutOfRange) {
    const cv::Mat map(4, 4, CV_32F, cv::Scalar(1));
    EXPECT_THROW(postprocess(map, {.blur = -0.1}), Error);
    EXPECT_THROW(postprocess(map, {.center_bias = 1.5}), Error);
    EXPECT_THROW(postprocess(map, {.blur = NAN}), Error);
    try {
        validate(Postprocess{.blur = 2});
        FAIL();
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("blur"), std::string::npos) << error.what();
    }
}

// The map's peak lands where Maps::to_input puts its pixel.
TEST(Postprocess, ToInputSizePutsEachMapPixelWhereMapsSaysItLies) {
    Maps maps;
    maps.map_level = 4;
    maps.input_size = {640, 480};
    cv::Mat map(30, 40, CV_32F, cv::Scalar(0));
    map.at<float>(10, 20) = 1;
    const cv::Mat out = to_input_size(map, maps);
    ASSERT_EQ(out.size(), maps.input_size);
    cv::Point peak;
    cv::minMaxLoc(out, nullptr, nullptr, nullptr, &peak);
    const cv::Point2f expected = maps.to_input({20, 10});
    EXPECT_LE(std::abs(peak.x - expected.x), 0.5f);
    EXPECT_LE(std::abs(peak.y - expected.y), 0.5f);
    const cv::Point2f back = maps.to_map(expected);
    EXPECT_FLOAT_EQ(back.x, 20);
    EXPECT_FLOAT_EQ(back.y, 10);
}

}  // namespace
}  // namespace saccade
