// Conformance of every pass: the CPU reference function against the shader on the same inputs.
// Each pass's inputs are the Vulkan backend's own planes of the frame before it, downloaded from
// the arena, so that a pass is judged alone and differences do not accumulate (src/pass_runner.hpp,
// which the per-pass benchmarks time too).
//
// Tolerances, as max |CPU − Vulkan| over the range of the CPU map (the iterative N(·) the same as
// the maxima's: the same sums in the same order, its reductions of minimum and maximum exact):
//   channels, pyr_down, gabor, center_surround, across_scale_sum: 1e-6 — the same float
//     operations in the same order (`precise` forbids fused multiply-adds), only division and
//     square roots may round apart. Gabor: of the larger of the map's and its input's range — on
//     the smallest levels (2×1, 2×2) the DC-free kernels leave only rounding noise of a nearly
//     uniform input, whose own range is ~1e-7; kernels wider than 15 pixels the CPU takes as
//     cv::filter2D's 2-D correlation, summed in another order (the _gabor6x19 cases).
//   normalize, saliency: 1e-4 — the CPU sums the local maxima in double, the shader in float
//     over a tree; the factor (M − m̄)² carries that rounding to every pixel.
//   surprise: 1e-4 — lnΓ and ψ in float (Lanczos and the asymptotic series) against glibc's.
#include <functional>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "cpu/passes.hpp"
#include "pass_runner.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan/vulkan_engine.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

constexpr double exact_tolerance = 1e-6, normalize_tolerance = 1e-4, surprise_tolerance = 1e-4;

cv::Mat synthetic_image(cv::Size size) {
    cv::Mat image(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 255 / size.width), 90, static_cast<uchar>(y * 255 / size.height));
    cv::rectangle(image, {size.width / 5, size.height / 4, size.width / 8, size.height / 8}, {0, 0, 255}, cv::FILLED);
    cv::circle(image, {2 * size.width / 3, size.height / 2}, size.height / 10, {255, 255, 0}, cv::FILLED);
    cv::line(image, {size.width / 10, 3 * size.height / 4}, {size.width / 2, size.height - 5}, {255, 255, 255}, 3);
    cv::RNG rng(7);
    cv::Mat noise(size, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 24);
    return image + noise;
}

cv::Mat sample_image(const std::string& name, cv::Size size) {
    cv::Mat image;
    if (name == "vtest.avi") {
        cv::VideoCapture video(test::data_file(name).string());
        video.read(image);
    } else {
        image = cv::imread(test::data_file(name).string(), cv::IMREAD_COLOR);
    }
    EXPECT_FALSE(image.empty()) << name;
    if (image.empty()) return synthetic_image(size);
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
            GetParam().image == "synthetic" ? synthetic_image(GetParam().size) : sample_image(GetParam().image, GetParam().size);
        runner_ = std::make_unique<PassRunner>(config_, frame);
    }

    // Every output of the CPU pass against the Vulkan pass's: max |CPU − Vulkan| ≤ allowed(output).
    void expect_conformant(Pass pass, const std::function<double(const PassOutput&)>& allowed) {
        runner_->run_cpu(pass);
        ASSERT_FALSE(runner_->outputs(pass).empty());
        for (const PassOutput& out : runner_->outputs(pass)) {
            ASSERT_EQ(out.cpu.size(), out.vulkan.size()) << out.what;
            ASSERT_EQ(out.cpu.type(), out.vulkan.type()) << out.what;
            EXPECT_LE(cv::norm(out.cpu, out.vulkan, cv::NORM_INF), allowed(out)) << out.what;
        }
    }

    // The tolerance over the range of the CPU map.
    static std::function<double(const PassOutput&)> relative(double tolerance) {
        return [tolerance](const PassOutput& out) { return tolerance * test::value_range(out.cpu); };
    }

    Config config_;
    std::unique_ptr<PassRunner> runner_;
};

TEST_P(VulkanPasses, Channels) { expect_conformant(Pass::channels, relative(exact_tolerance)); }

TEST_P(VulkanPasses, PyrDown) { expect_conformant(Pass::pyr_down, relative(exact_tolerance)); }

TEST_P(VulkanPasses, Gabor) {
    expect_conformant(Pass::gabor, [](const PassOutput& out) {
        return exact_tolerance * std::max(test::value_range(out.cpu), test::value_range(out.input));
    });
}

TEST_P(VulkanPasses, CenterSurround) { expect_conformant(Pass::center_surround, relative(exact_tolerance)); }

TEST_P(VulkanPasses, Normalize) { expect_conformant(Pass::normalize, relative(normalize_tolerance)); }

TEST_P(VulkanPasses, AcrossScaleSum) {
    // Ō = Σ_θ N(⊕ N(O_θ)): its second stage normalises.
    expect_conformant(Pass::across_scale_sum, [](const PassOutput& out) {
        return (out.what == "Ō" ? normalize_tolerance : exact_tolerance) * test::value_range(out.cpu);
    });
}

TEST_P(VulkanPasses, Saliency) { expect_conformant(Pass::saliency, relative(normalize_tolerance)); }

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
    vulkan::VulkanEngine engine(config, {});
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    cpu::SurpriseState state;
    cv::Mat frame, cpu;
    for (int i = 0; i < 6 && video.read(frame); ++i) {
        const Maps& maps = engine.process(frame);
        cpu::surprise(maps.saliency, config.surprise, state, cpu);
        double lo = 0, hi = 0;
        cv::minMaxLoc(cpu, &lo, &hi);
        if (i == 0) EXPECT_EQ(hi, 0.0);
        // Relative to LS's range, with a floor of 1e-5 bits: the KL is a difference of terms of
        // order 1 (lnΓ, ψ, logarithms of α and β) whose float values carry that much rounding.
        EXPECT_LE(cv::norm(cpu, maps.surprise, cv::NORM_INF), std::max(surprise_tolerance * (hi - lo), 1e-5)) << "frame " << i;
    }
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
