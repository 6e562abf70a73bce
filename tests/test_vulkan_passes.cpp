// Conformance of every pass: the CPU reference function against the shader on the same inputs.
// Each pass's inputs are the Vulkan backend's own planes of the frame before it, downloaded from
// the arena, so that a pass is judged alone and differences do not accumulate.
//
// Tolerances, as max |CPU − Vulkan| over the range of the CPU map:
//   channels, pyr_down, gabor, center_surround, across_scale_sum: 1e-6 — the same float
//     operations in the same order (`precise` forbids fused multiply-adds), only division and
//     square roots may round apart. Gabor: of the larger of the map's and its input's range — on
//     the smallest levels (2×1, 2×2) the DC-free kernels leave only rounding noise of a nearly
//     uniform input, whose own range is ~1e-7; kernels wider than 15 pixels the CPU takes as
//     cv::filter2D's 2-D correlation, summed in another order (the _gabor6x19 cases).
//   normalize, saliency: 1e-4 — the CPU sums the local maxima in double, the shader in float
//     over a tree; the factor (M − m̄)² carries that rounding to every pixel.
//   surprise: 1e-4 — lnΓ and ψ in float (Lanczos and the asymptotic series) against glibc's.
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "cpu/passes.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan/vulkan_engine.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

using test::relative_max_diff;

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
};

std::string case_name(const testing::TestParamInfo<ConformanceCase>& info) {
    std::string name = info.param.image.substr(0, info.param.image.find('.')) + "_" +
                       std::to_string(info.param.size.width) + "x" + std::to_string(info.param.size.height);
    const GaborConfig& g = info.param.gabor;
    if (g.orientations != GaborConfig{}.orientations || g.size != GaborConfig{}.size)
        name += "_gabor" + std::to_string(g.orientations) + "x" + std::to_string(g.size);
    return name;
}

class VulkanPasses : public test::VulkanTest, public testing::WithParamInterface<ConformanceCase> {
protected:
    void SetUp() override {
        VulkanTest::SetUp();
        config_.gabor = GetParam().gabor;
        frame_ = GetParam().image == "synthetic" ? synthetic_image(GetParam().size) : sample_image(GetParam().image, GetParam().size);
        engine_ = std::make_unique<vulkan::VulkanEngine>(config_, PipelineOptions{.keep_features = true});
        engine_->process(frame_);
        engine_->download_all();
    }

    const vulkan::FrameLayout& layout() const { return engine_->layout(); }
    cv::Mat plane(uint32_t offset, int level) const { return engine_->plane(offset, layout().sizes[level]); }
    // A level as the CPU keeps it: (I, RG, BY), from the device's vec4s (I, RG, BY, 0).
    cv::Mat pyramid(int level) const {
        cv::Mat bgr;
        cv::cvtColor(engine_->plane(layout().pyramid[level], layout().sizes[level], CV_32FC4), bgr, cv::COLOR_BGRA2BGR);
        return bgr;
    }
    // θ's energy plane, from its group's vec4 plane.
    cv::Mat gabor(int level, int theta) const {
        cv::Mat energy;
        cv::extractChannel(engine_->plane(layout().gabor[level] + 4 * (theta / 4) * layout().plane_words(level),
                                          layout().sizes[level], CV_32FC4),
                           energy, theta % 4);
        return energy;
    }
    int center_of(int k) const { return layout().pairs[k % layout().pairs.size()].center; }
    // N(·) of feature map k as the device applies it: ((v − lo)·scale)·factor, from its entry.
    cv::Mat normalised(int k) const {
        const cv::Mat entry = engine_->plane(layout().feature_table + k * vulkan::entry_words, {vulkan::entry_words, 1});
        const float lo = entry.at<float>(vulkan::entry_lo), scale = entry.at<float>(vulkan::entry_scale),
                    factor = entry.at<float>(vulkan::entry_factor);
        cv::Mat out = plane(layout().features[k], center_of(k)).clone();
        out.forEach<float>([&](float& v, const int*) { v = ((v - lo) * scale) * factor; });
        return out;
    }
    cv::Mat map_plane(uint32_t offset) const { return plane(offset, layout().map_level); }

    Config config_;
    cv::Mat frame_;
    std::unique_ptr<vulkan::VulkanEngine> engine_;
};

TEST_P(VulkanPasses, Channels) {
    cv::Mat cpu;
    cpu::channels(frame_, config_.channels, cpu);
    EXPECT_LE(relative_max_diff(cpu, pyramid(0)), exact_tolerance);
}

TEST_P(VulkanPasses, PyrDown) {
    cv::Mat cpu;
    for (int level = 1; level < static_cast<int>(layout().sizes.size()); ++level) {
        cpu::pyr_down(pyramid(level - 1), cpu);
        EXPECT_LE(relative_max_diff(cpu, pyramid(level)), exact_tolerance) << "level " << level;
    }
}

TEST_P(VulkanPasses, Gabor) {
    const cpu::GaborKernels kernels = cpu::make_gabor_kernels(config_.gabor);
    cv::Mat cpu, scratch, intensity;
    for (int level = layout().first_gabor_level; level < static_cast<int>(layout().sizes.size()); ++level)
        for (int theta = 0; theta < layout().orientations; ++theta) {
            cv::extractChannel(pyramid(level), intensity, 0);
            cpu::gabor(intensity, kernels, theta, cpu, scratch);
            const double scale = std::max(test::value_range(cpu), test::value_range(intensity));
            EXPECT_LE(cv::norm(cpu, gabor(level, theta), cv::NORM_INF), exact_tolerance * scale)
                << "level " << level << " θ " << theta;
        }
}

TEST_P(VulkanPasses, CenterSurround) {
    const int pairs = static_cast<int>(layout().pairs.size());
    cv::Mat cpu, scratch, center, surround;
    for (int k = 0; k < layout().feature_count; ++k) {
        const auto [c, s] = layout().pairs[k % pairs];
        const int channel = k / pairs;
        if (channel < 3) {
            cv::extractChannel(pyramid(c), center, channel);
            cv::extractChannel(pyramid(s), surround, channel);
        } else {
            center = gabor(c, channel - 3);
            surround = gabor(s, channel - 3);
        }
        cpu::center_surround(center, surround, s - c, cpu, scratch);
        EXPECT_LE(relative_max_diff(cpu, plane(layout().features[k], c)), exact_tolerance) << "feature map " << k;
    }
}

TEST_P(VulkanPasses, Normalize) {
    cv::Mat cpu;
    for (int k = 0; k < layout().feature_count; ++k) {
        cpu::normalize(plane(layout().features[k], center_of(k)), config_.normalize, cpu);
        EXPECT_LE(relative_max_diff(cpu, normalised(k)), normalize_tolerance)
            << "feature map " << k;
    }
}

TEST_P(VulkanPasses, AcrossScaleSum) {
    const int pairs = static_cast<int>(layout().pairs.size());
    const uint32_t n = layout().plane_words(layout().map_level);
    std::vector<cv::Mat> normalised;
    for (int k = 0; k < layout().feature_count; ++k) normalised.push_back(this->normalised(k));
    const auto sum = [&](int first, int count) {
        std::vector<cpu::LevelMap> maps;
        for (int k = first; k < first + count; ++k) maps.push_back({&normalised[k], center_of(k)});
        cv::Mat out, scratch;
        cpu::across_scale_sum(maps, layout().map_level, layout().map_size(), out, scratch);
        return out;
    };
    EXPECT_LE(relative_max_diff(sum(0, pairs), map_plane(layout().conspicuity)), exact_tolerance) << "Ī";
    EXPECT_LE(relative_max_diff(sum(pairs, 2 * pairs), map_plane(layout().conspicuity + n)), exact_tolerance) << "C̄";
    // Stage 2: Ō = Σ_θ N(⊕ N(O_θ)).
    cv::Mat orientation(layout().map_size(), CV_32F, cv::Scalar(0));
    for (int theta = 0; theta < layout().orientations; ++theta) {
        cv::Mat o = sum((3 + theta) * pairs, pairs);
        cpu::normalize(o, config_.normalize, o);
        orientation += o;
    }
    EXPECT_LE(relative_max_diff(orientation, map_plane(layout().conspicuity + 2 * n)), normalize_tolerance) << "Ō";
}

TEST_P(VulkanPasses, Saliency) {
    const uint32_t n = layout().plane_words(layout().map_level);
    const std::array<cv::Mat, 3> conspicuity{map_plane(layout().conspicuity), map_plane(layout().conspicuity + n),
                                             map_plane(layout().conspicuity + 2 * n)};
    cv::Mat cpu, scratch;
    cpu::saliency(conspicuity, config_.weights, config_.normalize, cpu, scratch);
    EXPECT_LE(relative_max_diff(cpu, map_plane(layout().saliency)), normalize_tolerance);
}

INSTANTIATE_TEST_SUITE_P(Images, VulkanPasses,
                         testing::Values(ConformanceCase{"synthetic", {640, 480}}, ConformanceCase{"synthetic", {641, 479}},
                                         ConformanceCase{"synthetic", {333, 257}}, ConformanceCase{"fruits.jpg", {640, 480}},
                                         ConformanceCase{"fruits.jpg", {641, 479}}, ConformanceCase{"fruits.jpg", {333, 257}},
                                         ConformanceCase{"smarties.png", {640, 480}}, ConformanceCase{"smarties.png", {641, 479}},
                                         ConformanceCase{"smarties.png", {333, 257}}, ConformanceCase{"vtest.avi", {640, 480}},
                                         ConformanceCase{"vtest.avi", {641, 479}}, ConformanceCase{"vtest.avi", {333, 257}},
                                         ConformanceCase{"fruits.jpg", {333, 257}, {6, 19, 4.0f, 9.0f}},
                                         ConformanceCase{"smarties.png", {333, 257}, {3, 5, 1.0f, 3.0f}}),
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
        EXPECT_LE(cv::norm(cpu, maps.surprise, cv::NORM_INF), surprise_tolerance * std::max(hi - lo, 1e-3)) << "frame " << i;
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
