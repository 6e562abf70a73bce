// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Conformance of every pass: the CPU reference function against the shader on the same inputs.
// Each pass's inputs are the Vulkan backend's own planes of the frame before it, downloaded from
// the arena, so that a pass is judged alone and differences do not accumulate (src/pass_runner.hpp,
// which the per-pass benchmarks time too).
//
// The tolerances, pass by pass, and why: src/conformance.hpp.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "conformance.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

cv::Mat sample_image(const std::string& name, cv::Size size) {
    cv::Mat image;
    if (name == "vtest.avi") {
        cv::VideoCapture video(test::data_file(name).string());
        video.read(image);
    } else {
        image = cv::imread(test::data_file(name).string(), cv::IMREAD_COLOR);
    }
    EXPECT_FALSE(image.empty()) << name;
    if (image.empty()) return synthetic_frame(size);
    cv::Mat resized;
    cv::resize(image, resized, size, 0, 0, cv::INTER_AREA);
    return resized;
}

struct ConformanceCase {
    std::string image;  // "synthetic" or a sample file
    cv::Size size;
    GaborConfig gabor{};  // other kernels: more than one group of four θ, a partial group, wide kernels
    std::vector<int> centers = FeatureMapsConfig{}.centers;  // a centre at level 0: channels writes level 0
    NormalizeMethod method = NormalizeMethod::maxima;
};

std::string case_name(const testing::TestParamInfo<ConformanceCase>& info) {
    std::string name = info.param.image.substr(0, info.param.image.find('.')) + "_" +
                       std::to_string(info.param.size.width) + "x" + std::to_string(info.param.size.height);
    const GaborConfig& g = info.param.gabor;
    if (g.orientations != GaborConfig{}.orientations || g.size != GaborConfig{}.size)
        name += "_gabor" + std::to_string(g.orientations) + "x" + std::to_string(g.size);
    if (info.param.centers != FeatureMapsConfig{}.centers) {
        name += "_c";
        for (const int c : info.param.centers) name += std::to_string(c);
    }
    if (info.param.method != NormalizeMethod::maxima) name += "_" + to_string(info.param.method);
    return name;
}

class VulkanPasses : public test::VulkanTest, public testing::WithParamInterface<ConformanceCase> {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        config_.gabor = GetParam().gabor;
        config_.feature_maps.centers = GetParam().centers;
        config_.normalize.method = GetParam().method;
        const cv::Mat frame =
            GetParam().image == "synthetic" ? synthetic_frame(GetParam().size) : sample_image(GetParam().image, GetParam().size);
        runner_ = std::make_unique<PassRunner>(config_, frame);
    }

    // Every output of the CPU pass against the Vulkan pass's, within the pass's tolerance.
    void expect_conformant(Pass pass) {
        const std::vector<PassCheck> checks = check_pass(*runner_, pass);
        ASSERT_FALSE(checks.empty());
        for (const PassCheck& check : checks) EXPECT_LE(check.difference, check.tolerance) << check.what;
    }

    Config config_;
    std::unique_ptr<PassRunner> runner_;
};

TEST_P(VulkanPasses, Channels) { expect_conformant(Pass::channels); }

TEST_P(VulkanPasses, PyrDown) { expect_conformant(Pass::pyr_down); }

TEST_P(VulkanPasses, Gabor) { expect_conformant(Pass::gabor); }

TEST_P(VulkanPasses, CenterSurround) { expect_conformant(Pass::center_surround); }

TEST_P(VulkanPasses, Normalize) { expect_conformant(Pass::normalize); }

TEST_P(VulkanPasses, AcrossScaleSum) { expect_conformant(Pass::across_scale_sum); }

TEST_P(VulkanPasses, Saliency) { expect_conformant(Pass::saliency); }

INSTANTIATE_TEST_SUITE_P(Images, VulkanPasses,
                         testing::Values(ConformanceCase{"synthetic", {640, 480}}, ConformanceCase{"synthetic", {641, 479}},
                                         ConformanceCase{"synthetic", {333, 257}}, ConformanceCase{"fruits.jpg", {640, 480}},
                                         ConformanceCase{"fruits.jpg", {641, 479}}, ConformanceCase{"fruits.jpg", {333, 257}},
                                         ConformanceCase{"smarties.png", {640, 480}}, ConformanceCase{"smarties.png", {641, 479}},
                                         ConformanceCase{"smarties.png", {333, 257}}, ConformanceCase{"vtest.avi", {640, 480}},
                                         ConformanceCase{"vtest.avi", {641, 479}}, ConformanceCase{"vtest.avi", {333, 257}},
                                         ConformanceCase{"fruits.jpg", {333, 257}, {6, 19, 4.0f, 9.0f}},
                                         ConformanceCase{"smarties.png", {333, 257}, {3, 5, 1.0f, 3.0f}},
                                         ConformanceCase{"vtest.avi", {641, 479}, {}, {0, 1, 2}},
                                         // Small frames, their scales an octave lower (feature_maps.adapt).
                                         ConformanceCase{"fruits.jpg", {320, 240}}, ConformanceCase{"smarties.png", {259, 194}},
                                         ConformanceCase{"vtest.avi", {200, 150}},
                                         // The iterative N(·).
                                         ConformanceCase{"fruits.jpg", {640, 480}, {}, {2, 3, 4}, NormalizeMethod::iterative},
                                         ConformanceCase{"synthetic", {333, 257}, {}, {2, 3, 4}, NormalizeMethod::iterative}),
                         case_name);

// surprise over a short sequence, each mode and formula: the CPU pass fed the Vulkan S of every
// frame, so that its beliefs follow the same inputs.
struct SurpriseCase {
    SurpriseMemory memory;
    SurpriseFormula formula;
};

class VulkanSurprise : public test::VulkanTest, public testing::WithParamInterface<SurpriseCase> {};

TEST_P(VulkanSurprise, MatchesTheCpuPassFrameByFrame) {
    Config config;
    config.surprise.memory = GetParam().memory;
    config.surprise.formula = GetParam().formula;
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    std::vector<cv::Mat> frames(6);
    for (cv::Mat& frame : frames) ASSERT_TRUE(video.read(frame));
    const std::vector<PassCheck> checks = check_surprise(config, frames);
    ASSERT_EQ(checks.size(), frames.size());
    for (const PassCheck& check : checks) EXPECT_LE(check.difference, check.tolerance) << check.what;
    Pipeline vulkan(config, Backend::vulkan);
    EXPECT_EQ(cv::countNonZero(vulkan.process(frames[0]).surprise), 0) << "no surprise without a previous frame";
}

INSTANTIATE_TEST_SUITE_P(Modes, VulkanSurprise,
                         testing::Values(SurpriseCase{SurpriseMemory::paper, SurpriseFormula::exact},
                                         SurpriseCase{SurpriseMemory::paper, SurpriseFormula::as_printed},
                                         SurpriseCase{SurpriseMemory::accumulate, SurpriseFormula::exact},
                                         SurpriseCase{SurpriseMemory::accumulate, SurpriseFormula::as_printed}),
                         [](const testing::TestParamInfo<SurpriseCase>& info) {
                             return to_string(info.param.memory) + "_" + to_string(info.param.formula);
                         });

}  // namespace
}  // namespace saccade
