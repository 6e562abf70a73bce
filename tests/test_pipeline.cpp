// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The pipeline object: map shapes and ranges, the 54 feature maps, frame types, sizes, beliefs.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pipeline_checks.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"

namespace saccade {
namespace {

cv::Mat sample_image() {
    cv::Mat image = cv::imread(test::data_file("fruits.jpg").string());
    EXPECT_FALSE(image.empty());
    cv::resize(image, image, {640, 480});
    return image;
}

void expect_finite_in(const cv::Mat& map, double lo, double hi) {
    ASSERT_EQ(map.type(), CV_32F);
    EXPECT_TRUE(cv::checkRange(map, true, nullptr, lo, hi + 1e-6));
}

TEST(Pipeline, MapsAtLevelFourWithTheirRanges) {
    Pipeline pipeline(Config{});
    const Maps& maps = pipeline.process(sample_image());
    EXPECT_EQ(maps.input_size, cv::Size(640, 480));
    EXPECT_EQ(maps.map_level, 4);
    for (const cv::Mat& map : maps.conspicuity) {
        EXPECT_EQ(map.size(), cv::Size(40, 30));
        expect_finite_in(map, 0, 1e6);
    }
    EXPECT_EQ(maps.saliency.size(), cv::Size(40, 30));
    expect_finite_in(maps.saliency, 0, 1);
    double peak = 0;
    cv::minMaxLoc(maps.saliency, nullptr, &peak);
    EXPECT_GT(peak, 0.05);
    EXPECT_EQ(cv::countNonZero(maps.surprise), 0) << "LS is zero on the first frame";
    EXPECT_TRUE(maps.features.empty()) << "feature maps only on request";
}

// Six scale pairs of I, RG+, RG−, BY+, BY− and four orientations.
TEST(Pipeline, FiftyFourFeatureMapsOnRequest) {
    Pipeline pipeline(Config{}, Backend::cpu, {.keep_features = true});
    const Maps& maps = pipeline.process(sample_image());
    ASSERT_EQ(maps.features.size(), 54u);
    std::map<std::string, int> per_channel;
    for (const FeatureMap& f : maps.features) {
        ++per_channel[f.name];
        EXPECT_TRUE(f.surround - f.center == 3 || f.surround - f.center == 4) << f.name;
        EXPECT_EQ(f.map.size(), cv::Size(640 >> f.center, 480 >> f.center)) << f.name << f.center;
        expect_finite_in(f.map, 0, 1e6);
    }
    const std::map<std::string, int> expected{{"I", 6},   {"RG+", 6}, {"RG-", 6}, {"BY+", 6}, {"BY-", 6},
                                              {"O0", 6},  {"O45", 6}, {"O90", 6}, {"O135", 6}};
    EXPECT_EQ(per_channel, expected);
}

TEST(Pipeline, ReportsTheWallTimeOfEveryPass) {
    Pipeline pipeline(Config{});
    test::expect_pass_times(pipeline, sample_image(),
                            {"channels", "pyr_down", "gabor", "center_surround", "normalize", "across_scale_sum", "saliency", "surprise"});
}

// The maps hold the pixels of the map level inside the frame: ⌈side / 16⌉.
TEST(Pipeline, OddFrameSizes) {
    Pipeline pipeline(Config{});
    for (const cv::Size size : {cv::Size(641, 479), cv::Size(333, 257), cv::Size(256, 256)}) {
        cv::Mat frame;
        cv::resize(sample_image(), frame, size);
        const Maps& maps = pipeline.process(frame);
        EXPECT_EQ(maps.saliency.size(), cv::Size((size.width + 15) / 16, (size.height + 15) / 16)) << size;
        expect_finite_in(maps.saliency, 0, 1);
        EXPECT_EQ(maps.frame_index, 0) << "a new size restarts the sequence";
    }
}

TEST(Pipeline, RefusesFramesItCannotUseWithAReason) {
    Pipeline pipeline(Config{});
    auto message_of = [&](const cv::Mat& frame) {
        try {
            pipeline.process(frame);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message_of(cv::Mat()).find("empty"), std::string::npos);
    EXPECT_NE(message_of(cv::Mat(50, 300, CV_8UC3)).find("64 pixels a side"), std::string::npos);
    Config fixed;
    fixed.feature_maps.adapt = false;
    Pipeline strict(fixed);
    try {
        strict.process(cv::Mat(100, 300, CV_8UC3, cv::Scalar::all(0)));
        ADD_FAILURE() << "a 300×100 frame without adapt";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const char* key : {"256", "feature_maps.centers", "feature_maps.adapt"})
            EXPECT_NE(message.find(key), std::string::npos) << key << " in: " << message;
    }
    EXPECT_NE(message_of(cv::Mat(480, 640, CV_32FC3)).find("depth"), std::string::npos);
    EXPECT_NE(message_of(cv::Mat(480, 640, CV_8UC2)).find("channels"), std::string::npos);
}

TEST(Pipeline, ConvertsGreySixteenBitAndBgra) {
    Pipeline pipeline(Config{});
    const cv::Mat bgr = sample_image();
    cv::Mat grey, bgra, wide;
    cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
    cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
    bgr.convertTo(wide, CV_16U, 257);
    const cv::Mat reference = pipeline.process(bgr).saliency.clone();
    pipeline.reset();
    EXPECT_LT(cv::norm(pipeline.process(bgra).saliency, reference, cv::NORM_INF), 1e-6);
    pipeline.reset();
    EXPECT_LT(cv::norm(pipeline.process(wide).saliency, reference, cv::NORM_INF), 1e-6);
    pipeline.reset();
    const Maps& from_grey = pipeline.process(grey);
    EXPECT_EQ(cv::countNonZero(from_grey.conspicuity[1]), 0) << "grey has no colour conspicuity";
}

TEST(Pipeline, SurpriseIsHigherForAnOnsetThanForAStaticScene) {
    const cv::Mat background = sample_image();
    cv::Mat onset = background.clone();
    cv::circle(onset, {480, 120}, 30, cv::Scalar(255, 0, 255), cv::FILLED);
    Pipeline pipeline(Config{});
    pipeline.process(background);
    cv::Mat static_ls = pipeline.process(background).surprise.clone();
    pipeline.reset();
    pipeline.process(background);
    const Maps& maps = pipeline.process(onset);
    double static_peak = 0, onset_peak = 0;
    cv::Point where;
    cv::minMaxLoc(static_ls, nullptr, &static_peak);
    cv::minMaxLoc(maps.surprise, nullptr, &onset_peak, nullptr, &where);
    EXPECT_GT(onset_peak, static_peak);
    EXPECT_LT(cv::norm(maps.to_input(where) - cv::Point2f(480, 120)), 48.0);
}

// The paper's LS is for "onset, offset, and motion": with the defaults, an object that leaves a
// still scene gives its place the frame's LS peak, well above the still frames' peaks, and how
// much depends on ξ.
TEST(Pipeline, SurpriseIsHighestWhereAnObjectLeftAStillScene) {
    const cv::Mat background = sample_image();
    cv::Mat with_object = background.clone();
    cv::circle(with_object, {480, 120}, 30, cv::Scalar(255, 0, 255), cv::FILLED);
    std::vector<double> offset_peaks;
    for (const float xi : {0.5f, 0.7f}) {
        Config config;
        config.surprise.xi = xi;
        config.surprise.B = 1 / (1 - xi);
        Pipeline pipeline(config);
        double still_peak = 0;
        for (int frame = 0; frame < 30; ++frame) {
            double peak = 0;
            cv::minMaxLoc(pipeline.process(with_object).surprise, nullptr, &peak);
            if (frame >= 20) still_peak = std::max(still_peak, peak);
        }
        const Maps& maps = pipeline.process(background);
        double offset_peak = 0;
        cv::Point where;
        cv::minMaxLoc(maps.surprise, nullptr, &offset_peak, nullptr, &where);
        EXPECT_GE(offset_peak, 1.5 * still_peak) << "xi " << xi;
        EXPECT_LT(cv::norm(maps.to_input(where) - cv::Point2f(480, 120)), 48.0) << "xi " << xi;
        offset_peaks.push_back(offset_peak);
    }
    EXPECT_GT(offset_peaks[0], 1.5 * offset_peaks[1]) << "ξ matters: a shorter memory, a larger offset";
}

// The top-down bias: weights set on a running pipeline act as the configuration's would.
TEST(Pipeline, SetWeightsActsAsConfiguredWeights) {
    const WeightsConfig intensity_only{.intensity = 1, .color = 0, .orientation = 0};
    Config biased_config;
    biased_config.weights = intensity_only;
    Pipeline pipeline(Config{}), biased(biased_config);
    const cv::Mat before = pipeline.process(sample_image()).saliency.clone();
    pipeline.set_weights(intensity_only);
    EXPECT_EQ(pipeline.weights().color, 0.0f);
    const cv::Mat& after = pipeline.process(sample_image()).saliency;
    EXPECT_EQ(cv::norm(after, biased.process(sample_image()).saliency, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(after, before, cv::NORM_INF), 0.01);
    EXPECT_THROW(pipeline.set_weights({.intensity = -1}), Error);
    EXPECT_THROW(pipeline.set_weights({.intensity = 0, .color = 0, .orientation = 0}), Error);
}

TEST(Pipeline, EachModelHasItsOwnPipeline) {
    Config goncalves;
    goncalves.model = Model::goncalves;
    const auto error_of = [](const auto& make) {
        try {
            make();
        } catch (const Error& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    EXPECT_NE(error_of([&] { Pipeline{goncalves}; }).find("model goncalves runs in saccade::FoveaPipeline"), std::string::npos);
    EXPECT_NE(error_of([&] { FoveaPipeline{Config{}}; }).find("model itti runs in saccade::Pipeline"), std::string::npos);
    EXPECT_NE(error_of([&] { PipelineBatch(goncalves, 2); }).find("PipelineBatch: model goncalves"), std::string::npos);
}

TEST(Pipeline, ResetClearsTheBeliefs) {
    Pipeline pipeline(Config{});
    test::expect_reset_forgets_the_beliefs(pipeline, sample_image());
}

TEST(Pipeline, SurpriseOverAVideoSequence) {
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    ASSERT_TRUE(video.isOpened());
    Pipeline pipeline(Config{});
    cv::Mat frame;
    for (int i = 0; i < 10 && video.read(frame); ++i) {
        const Maps& maps = pipeline.process(frame);
        expect_finite_in(maps.surprise, 0, 10);
        EXPECT_EQ(maps.frame_index, i);
    }
}

TEST(Attend, WinnersInDescendingOrderWithInhibitionOfReturn) {
    cv::Mat map(30, 40, CV_32F, cv::Scalar(0));
    map.at<float>(5, 5) = 1.0f;
    map.at<float>(6, 6) = 0.9f;  // inside the first winner's IOR disk
    map.at<float>(20, 30) = 0.5f;
    const auto fixations = attend(map, {640, 480}, 5);
    ASSERT_EQ(fixations.size(), 2u);
    EXPECT_EQ(fixations[0].position, cv::Point2f(5 * 16, 5 * 16));
    EXPECT_FLOAT_EQ(fixations[0].value, 1.0f);
    EXPECT_EQ(fixations[1].position, cv::Point2f(30 * 16, 20 * 16));
    EXPECT_THROW(attend(cv::Mat(), {640, 480}, 1), Error);
}

}  // namespace
}  // namespace saccade
