// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "conformance.hpp"

#include <algorithm>
#include <iterator>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "cpu/fovea_passes.hpp"
#include "cpu/passes.hpp"
#include "saccade/error.hpp"
#include "vulkan/vulkan_engine.hpp"

namespace saccade {

namespace {

double tolerance_of(Pass pass, const std::string& what) {
    switch (pass) {
    case Pass::normalize:
    case Pass::saliency: return normalize_tolerance;
    case Pass::across_scale_sum: return what == "Ō" ? normalize_tolerance : exact_tolerance;  // Ō = Σ_θ N(⊕ N(O_θ))
    default: return exact_tolerance;
    }
}

// max |cpu − vulkan| / scale; +∞ when their sizes or types differ.
double max_diff(const cv::Mat& cpu, const cv::Mat& vulkan, double scale) {
    if (cpu.size() != vulkan.size() || cpu.type() != vulkan.type()) return std::numeric_limits<double>::infinity();
    return cv::norm(cpu, vulkan, cv::NORM_INF) / scale;
}

PassCheck compare(Pass pass, std::string what, const cv::Mat& cpu, const cv::Mat& vulkan, double scale, double tolerance) {
    return {std::string(pass_name(pass)), std::move(what), max_diff(cpu, vulkan, scale), tolerance};
}

// The right camera's view: every point 6 pixels further left.
cv::Mat right_of(const cv::Mat& left) {
    cv::Mat right;
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -6, 0, 1, 0);
    cv::warpAffine(left, right, shift, left.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
    return right;
}

cv::Mat region_map(int size, int seed, bool binary) {
    cv::Mat map(size, size, CV_32F);
    cv::RNG rng(seed);
    rng.fill(map, cv::RNG::UNIFORM, 0.0f, 1.0f);
    if (binary) cv::threshold(map, map, 0.5, 1.0, cv::THRESH_BINARY);
    return map;
}

}  // namespace

double value_range(const cv::Mat& map) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(map.reshape(1), &lo, &hi);
    return hi - lo > 0 ? hi - lo : 1.0;
}

double relative_max_diff(const cv::Mat& reference, const cv::Mat& other) { return max_diff(reference, other, value_range(reference)); }

std::vector<PassCheck> check_pass(PassRunner& runner, Pass pass) {
    runner.run_cpu(pass);
    std::vector<PassCheck> checks;
    for (const PassOutput& out : runner.outputs(pass)) {
        const double scale = pass == Pass::gabor ? std::max(value_range(out.cpu), value_range(out.input)) : value_range(out.cpu);
        checks.push_back(compare(pass, out.what, out.cpu, out.vulkan, scale, tolerance_of(pass, out.what)));
    }
    return checks;
}

std::vector<PassCheck> check_itti_passes(const Config& config, const cv::Mat& frame, int device) {
    PassRunner runner(config, frame, device);
    std::vector<PassCheck> checks;
    for (const Pass pass : itti_passes)
        if (pass != Pass::surprise) std::ranges::move(check_pass(runner, pass), std::back_inserter(checks));
    return checks;
}

std::vector<PassCheck> check_surprise(const Config& config, const std::vector<cv::Mat>& frames, int device) {
    vulkan::VulkanEngine engine(config, {.device = device});
    cpu::SurpriseState state;
    cv::Mat cpu;
    std::vector<PassCheck> checks;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Maps& maps = engine.process(frames[i]);
        cpu::surprise(maps.saliency, config.surprise, state, cpu);
        double lo = 0, hi = 0;
        cv::minMaxLoc(cpu, &lo, &hi);
        checks.push_back(compare(Pass::surprise, "frame " + std::to_string(i), cpu, maps.surprise,
                                 std::max(hi - lo, surprise_floor_bits / surprise_tolerance), surprise_tolerance));
    }
    return checks;
}

FoveaConformance::FoveaConformance(const Config& config, const cv::Mat& image, int device) : config_(config) {
    const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, 3, 0, 1, 2);
    cv::warpAffine(image, second_, shift, image.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
    right_ = right_of(second_);
    inputs_.centre = cv::Point2f(0.3f * image.cols, 0.6f * image.rows);
    const int n = config_.goncalves.size;
    inputs_.T = region_map(n, 1, false);
    inputs_.E = region_map(n, 2, false);
    inputs_.H = region_map(n, 3, true);
    inputs_.W = region_map(n, 4, false);
    inputs_.weights = TaskWeights{1.5f, 1, 2, 0.5f, 3, 0.25f, 1.5f, 0.75f, 2};
    pipeline_ = std::make_unique<FoveaPipeline>(config_, Backend::vulkan, PipelineOptions{.device = device});
    inputs_.right = right_of(image);
    first_F_ = pipeline_->process(image, inputs_).F.clone();
    inputs_.right = right_;
    maps_ = &pipeline_->process(second_, inputs_);
}

std::vector<PassCheck> FoveaConformance::check(Pass pass) const {
    const FoveaMaps& v = *maps_;
    const auto relative = [pass](std::string what, const cv::Mat& cpu, const cv::Mat& vulkan, double tolerance) {
        return compare(pass, std::move(what), cpu, vulkan, value_range(cpu), tolerance);
    };
    const int size = config_.goncalves.size;
    const model::DerivativeKernels kernels = model::make_derivative_kernels(config_.goncalves);
    std::array<cv::Mat, 2> scratch;
    switch (pass) {
    case Pass::fovea: {
        cv::Mat F;
        cpu::fovea(second_, v.windows, size, F);
        return {relative("F", F, v.F, fovea_tolerance), relative("ΔF", cv::Mat(v.F - first_F_), v.difference, fovea_tolerance)};
    }
    case Pass::gaussian_derivatives: {
        cpu::DerivativeMaps cpu;
        cpu::gaussian_derivatives(v.F, v.difference, size, kernels, cpu, scratch);
        cv::Mat right_F, right_I2;
        cpu::fovea(right_, v.windows, size, right_F);
        cpu::magnitudes(right_F, size, kernels, 2, right_I2, scratch);
        return {relative("I0", cpu.I0, v.I0, derivative_tolerance), relative("I1", cpu.I1, v.I1, derivative_tolerance),
                relative("I2", cpu.I2, v.I2, derivative_tolerance), relative("M", cpu.M, v.M, derivative_tolerance),
                relative("I2 of the right image", right_I2, v.I2_right, derivative_tolerance)};
    }
    case Pass::disparity: {
        cv::Mat shifts, D;
        cpu::disparity(v.I2, v.I2_right, v.windows, config_.goncalves, shifts, D);
        return {relative("D", D, v.D, disparity_tolerance)};
    }
    case Pass::fovea_saliency: {
        cv::Mat S;
        cpu::fovea_saliency({v.I0, v.I1, v.I2, v.M}, v.D, v.E, v.P, v.T, v.H, v.W, *inputs_.weights, S);
        return {relative("S", S, v.S, fovea_saliency_tolerance)};
    }
    default: throw Error("FoveaConformance: " + std::string(pass_name(pass)) + " is no pass of the goncalves model");
    }
}

std::vector<PassCheck> FoveaConformance::check_all() const {
    std::vector<PassCheck> checks;
    for (const Pass pass : goncalves_passes) std::ranges::move(check(pass), std::back_inserter(checks));
    return checks;
}

cv::Mat synthetic_frame(cv::Size size, int step) {
    cv::Mat image(size, CV_8UC3);
    for (int y = 0; y < size.height; ++y)
        for (int x = 0; x < size.width; ++x)
            image.at<cv::Vec3b>(y, x) = cv::Vec3b(static_cast<uchar>(x * 255 / size.width), 90, static_cast<uchar>(y * 255 / size.height));
    const cv::Point move(step, step);
    cv::rectangle(image, cv::Rect(size.width / 5, size.height / 4, size.width / 8, size.height / 8) + move, {0, 0, 255}, cv::FILLED);
    cv::circle(image, cv::Point(2 * size.width / 3, size.height / 2) + move, size.height / 10, {255, 255, 0}, cv::FILLED);
    cv::line(image, cv::Point(size.width / 10, 3 * size.height / 4) + move, cv::Point(size.width / 2, size.height - 5) + move,
             {255, 255, 255}, 3);
    cv::RNG rng(7);
    cv::Mat noise(size, CV_8UC3);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 24);
    return image + noise;
}

}  // namespace saccade
