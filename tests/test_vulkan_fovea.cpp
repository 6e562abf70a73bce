// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Conformance of the goncalves model's passes: the CPU reference function against the shader on
// the Vulkan backend's own inputs (its F and ΔF for the derivatives, its maps for the saliency),
// so that each pass is judged alone (src/conformance.hpp, where the tolerances are argued). Two
// frames, the second shifted, for a frame difference, each with a right image shifted 6 pixels
// for the disparity; a moved fovea centre, and region maps and weights that are all non-zero.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "conformance.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

struct FoveaCase {
    std::string image;  // "random" or a sample file
    cv::Size size;
};

std::string case_name(const testing::TestParamInfo<FoveaCase>& info) {
    return info.param.image.substr(0, info.param.image.find('.')) + "_" + std::to_string(info.param.size.width) + "x" +
           std::to_string(info.param.size.height);
}

class VulkanFovea : public test::VulkanTest, public testing::WithParamInterface<FoveaCase> {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        config_.model = Model::goncalves;
        const FoveaCase& c = GetParam();
        cv::Mat image(c.size, CV_8UC3);
        if (c.image == "random") {
            cv::RNG(5).fill(image, cv::RNG::UNIFORM, 0, 256);
        } else {
            cv::resize(cv::imread(test::data_file(c.image).string(), cv::IMREAD_COLOR), image, c.size, 0, 0, cv::INTER_AREA);
        }
        conformance_ = std::make_unique<FoveaConformance>(config_, image);
    }

    void expect_conformant(Pass pass) {
        const std::vector<PassCheck> checks = conformance_->check(pass);
        ASSERT_FALSE(checks.empty());
        for (const PassCheck& check : checks) EXPECT_LE(check.difference, check.tolerance) << check.what;
    }

    Config config_;
    std::unique_ptr<FoveaConformance> conformance_;
};

TEST_P(VulkanFovea, Fovea) {
    expect_conformant(Pass::fovea);
    const FoveaMaps& maps = conformance_->maps();
    EXPECT_GT(cv::norm(maps.F - conformance_->first_F(), cv::NORM_INF), 0.01) << "the shifted frame differs";
}

TEST_P(VulkanFovea, GaussianDerivatives) {
    expect_conformant(Pass::gaussian_derivatives);
    EXPECT_GT(cv::norm(conformance_->maps().M, cv::NORM_INF), 0);
    EXPECT_FALSE(conformance_->maps().I2_right.empty());
}

TEST_P(VulkanFovea, Disparity) {
    expect_conformant(Pass::disparity);
    const cv::Mat& D = conformance_->maps().D;
    EXPECT_GT(cv::countNonZero(D), D.total() / 2) << "most cells see the shift";
}

TEST_P(VulkanFovea, FoveaSaliency) { expect_conformant(Pass::fovea_saliency); }

TEST_P(VulkanFovea, EndToEndAsTheCpuBackend) {
    const cv::Mat& second = conformance_->frame();
    const FoveaInputs& inputs = conformance_->inputs();
    FoveaPipeline vulkan(config_, Backend::vulkan);
    FoveaPipeline cpu(config_, Backend::cpu);
    cpu.process(second, inputs);
    vulkan.process(second, inputs);
    const FoveaMaps& c = cpu.process(second, inputs);  // ΔF = 0 on both: the same frame twice
    const FoveaMaps& v = vulkan.process(second, inputs);
    EXPECT_LE(relative_max_diff(c.S, v.S), derivative_tolerance);
    EXPECT_LE(relative_max_diff(c.D, v.D), disparity_tolerance);
    EXPECT_EQ(c.windows, v.windows);
    // Without the right image (the commands are recorded again): D = 0 on both.
    FoveaInputs mono = inputs;
    mono.right = cv::Mat();
    const cv::Mat cpu_S = cpu.process(second, mono).S.clone();
    const FoveaMaps& v_mono = vulkan.process(second, mono);
    EXPECT_EQ(cv::countNonZero(v_mono.D), 0);
    EXPECT_TRUE(v_mono.I2_right.empty());
    EXPECT_LE(relative_max_diff(cpu_S, v_mono.S), derivative_tolerance);
    const FoveaMaps& maps = vulkan.process(second, inputs);
    ASSERT_EQ(maps.pass_times.size(), goncalves_passes.size());  // lavapipe has timestamps
    for (std::size_t i = 0; i < goncalves_passes.size(); ++i) EXPECT_EQ(maps.pass_times[i].pass, pass_name(goncalves_passes[i]));
}

INSTANTIATE_TEST_SUITE_P(Images, VulkanFovea,
                         testing::Values(FoveaCase{"random", {640, 480}}, FoveaCase{"fruits.jpg", {641, 479}},
                                         FoveaCase{"baboon.jpg", {333, 257}}),
                         case_name);

}  // namespace
}  // namespace saccade
