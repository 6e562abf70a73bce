// Conformance of the goncalves model's passes: the CPU reference function against the shader on
// the Vulkan backend's own inputs (its F and ΔF for the derivatives, its maps for the salience),
// so that each pass is judged alone. Two frames, the second shifted, for a frame difference, each
// with a right image shifted 6 pixels for the disparity; a moved fovea centre, and region maps and
// weights that are all non-zero.
//
// Tolerances, as max |CPU − Vulkan| over the range of the CPU map:
//   fovea (F and ΔF): 1e-6 — the 8-bit sums are exact integers on both; only the one division
//     may round apart (the shader's division is not correctly rounded). Measured: 0.
//   gaussian_derivatives: 2e-6 — cv::sepFilter2D sums symmetric taps pairwise and in SIMD
//     order, the shader tap by tap; the squares double the relative rounding. Measured ≤ 5.7e-7.
//   disparity: 1e-6 — the same sums of squared differences in the same order give the same
//     shifts; D = d·W_k / (R·W_0) is one division. Measured: 0.
//   salience: 1e-6 — the same sums in the same order; w / max is a division again. Measured: 0.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cpu/fovea_passes.hpp"
#include "pass_table.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

using test::relative_max_diff;

constexpr double fovea_tolerance = 1e-6, derivative_tolerance = 2e-6, disparity_tolerance = 1e-6, salience_tolerance = 1e-6;

struct FoveaCase {
    std::string image;  // "random" or a sample file
    cv::Size size;
};

std::string case_name(const testing::TestParamInfo<FoveaCase>& info) {
    return info.param.image.substr(0, info.param.image.find('.')) + "_" + std::to_string(info.param.size.width) + "x" +
           std::to_string(info.param.size.height);
}

cv::Mat region_map(int size, int seed, bool binary) {
    cv::Mat map(size, size, CV_32F);
    cv::RNG rng(seed);
    rng.fill(map, cv::RNG::UNIFORM, 0.0f, 1.0f);
    if (binary) cv::threshold(map, map, 0.5, 1.0, cv::THRESH_BINARY);
    return map;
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
        const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 3, 0, 1, 2);
        cv::warpAffine(image, second_, shift, c.size, cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
        right_ = right_of(second_);
        inputs_.centre = cv::Point2f(0.3f * c.size.width, 0.6f * c.size.height);
        const int n = config_.goncalves.size;
        inputs_.T = region_map(n, 1, false);
        inputs_.E = region_map(n, 2, false);
        inputs_.H = region_map(n, 3, true);
        inputs_.weights = TaskWeights{1.5f, 1, 2, 0.5f, 3, 0.25f, 1.5f, 0.75f, 2};
        pipeline_ = std::make_unique<Pipeline>(config_, Backend::vulkan);
        inputs_.right = right_of(image);
        first_F_ = pipeline_->process(image, inputs_).fovea.F.clone();
        inputs_.right = right_;
        maps_ = &pipeline_->process(second_, inputs_).fovea;
    }

    // The right camera's view: every point 6 pixels further left.
    static cv::Mat right_of(const cv::Mat& left) {
        cv::Mat right;
        const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -6, 0, 1, 0);
        cv::warpAffine(left, right, shift, left.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
        return right;
    }

    Config config_;
    cv::Mat second_, right_, first_F_;
    FoveaInputs inputs_;
    std::unique_ptr<Pipeline> pipeline_;
    const FoveaMaps* maps_ = nullptr;
};

TEST_P(VulkanFovea, Fovea) {
    cv::Mat F;
    cpu::fovea(second_, maps_->windows, config_.goncalves.size, F);
    EXPECT_LE(relative_max_diff(F, maps_->F), fovea_tolerance);
    const cv::Mat difference = maps_->F - first_F_;
    EXPECT_GT(cv::norm(difference, cv::NORM_INF), 0.01) << "the shifted frame differs";
    EXPECT_LE(relative_max_diff(difference, maps_->difference), fovea_tolerance);
}

TEST_P(VulkanFovea, GaussianDerivatives) {
    cpu::DerivativeMaps cpu;
    std::array<cv::Mat, 2> scratch;
    cpu::gaussian_derivatives(maps_->F, maps_->difference, config_.goncalves.size, cpu::make_derivative_kernels(config_.goncalves), cpu,
                              scratch);
    EXPECT_LE(relative_max_diff(cpu.I0, maps_->I0), derivative_tolerance);
    EXPECT_LE(relative_max_diff(cpu.I1, maps_->I1), derivative_tolerance);
    EXPECT_LE(relative_max_diff(cpu.I2, maps_->I2), derivative_tolerance);
    EXPECT_LE(relative_max_diff(cpu.M, maps_->M), derivative_tolerance);
    EXPECT_GT(cv::norm(maps_->M, cv::NORM_INF), 0);
}

TEST_P(VulkanFovea, RightImage) {
    cv::Mat F, I2;
    std::array<cv::Mat, 2> scratch;
    cpu::fovea(right_, maps_->windows, config_.goncalves.size, F);
    cpu::magnitudes(F, config_.goncalves.size, cpu::make_derivative_kernels(config_.goncalves), 2, I2, scratch);
    EXPECT_LE(relative_max_diff(I2, maps_->I2_right), derivative_tolerance);
}

TEST_P(VulkanFovea, Disparity) {
    cv::Mat shift, D;
    cpu::disparity(maps_->I2, maps_->I2_right, maps_->windows, config_.goncalves, shift, D);
    EXPECT_LE(relative_max_diff(D, maps_->D), disparity_tolerance);
    EXPECT_GT(cv::countNonZero(D), D.total() / 2) << "most cells see the shift";
}

TEST_P(VulkanFovea, Salience) {
    cv::Mat S;
    cpu::salience({maps_->I0, maps_->I1, maps_->I2, maps_->M}, maps_->D, maps_->E, maps_->P, maps_->T, maps_->H, *inputs_.weights, S);
    EXPECT_LE(relative_max_diff(S, maps_->S), salience_tolerance);
}

TEST_P(VulkanFovea, EndToEndAsTheCpuBackend) {
    Pipeline cpu(config_, Backend::cpu);
    cpu.process(second_, inputs_);
    const FoveaMaps& c = cpu.process(second_, inputs_).fovea;  // ΔF = 0 on both: the same frame twice
    const FoveaMaps& v = pipeline_->process(second_, inputs_).fovea;
    EXPECT_LE(relative_max_diff(c.S, v.S), derivative_tolerance);
    EXPECT_LE(relative_max_diff(c.D, v.D), disparity_tolerance);
    EXPECT_EQ(c.windows, v.windows);
    // Without the right image (the commands are recorded again): D = 0 on both.
    FoveaInputs mono = inputs_;
    mono.right = cv::Mat();
    const cv::Mat cpu_S = cpu.process(second_, mono).fovea.S.clone();
    const FoveaMaps& v_mono = pipeline_->process(second_, mono).fovea;
    EXPECT_EQ(cv::countNonZero(v_mono.D), 0);
    EXPECT_TRUE(v_mono.I2_right.empty());
    EXPECT_LE(relative_max_diff(cpu_S, v_mono.S), derivative_tolerance);
    const Maps& maps = pipeline_->process(second_, inputs_);
    ASSERT_EQ(maps.pass_times.size(), goncalves_passes.size());  // lavapipe has timestamps
    for (std::size_t i = 0; i < goncalves_passes.size(); ++i) EXPECT_EQ(maps.pass_times[i].pass, pass_name(goncalves_passes[i]));
}

INSTANTIATE_TEST_SUITE_P(Images, VulkanFovea,
                         testing::Values(FoveaCase{"random", {640, 480}}, FoveaCase{"fruits.jpg", {641, 479}},
                                         FoveaCase{"baboon.jpg", {333, 257}}),
                         case_name);

}  // namespace
}  // namespace saccade
