// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The conformance of every pass of both models: each pass's CPU reference function against its
// shader on the Vulkan backend's own inputs (src/pass_runner.hpp), so that a pass is judged alone,
// with the tolerance argued for it (below). The conformance tests
// (tests/test_vulkan_passes.cpp, tests/test_vulkan_fovea.cpp) and `saccade selftest` run these
// checks; neither keeps a copy of them. Not part of the installed library.
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "pass_runner.hpp"
#include "pass_table.hpp"
#include "saccade/config.hpp"
#include "saccade/fovea.hpp"
#include "saccade/fovea_pipeline.hpp"

namespace saccade {

// Tolerances, as max |CPU − Vulkan| over the range of the CPU map.
// The Itti model (the iterative N(·) the same as the maxima's: the same sums in the same order,
// its reductions of minimum and maximum exact):
//   channels, pyr_down, gabor, center_surround, across_scale_sum: 1e-6 — the same float
//     operations in the same order (`precise` forbids fused multiply-adds), only division and
//     square roots may round apart. Gabor: of the larger of the map's and its input's range — on
//     the smallest levels (2×1, 2×2) the DC-free kernels leave only rounding noise of a nearly
//     uniform input, whose own range is ~1e-7; kernels wider than 15 pixels the CPU takes as
//     cv::filter2D's 2-D correlation, summed in another order.
//   normalize, saliency: 1e-4 — the CPU sums the local maxima in double, the shader in float
//     over a tree; the factor (M − m̄)² carries that rounding to every pixel.
//   surprise: 1e-4 of LS's range, with a floor of 1e-5 bits — lnΓ and ψ in float (Lanczos and the
//     asymptotic series) against glibc's; the KL is a difference of terms of order 1 (lnΓ, ψ,
//     logarithms of α and β) whose float values carry that much rounding.
// The goncalves model:
//   fovea (F and ΔF): 1e-6 — the 8-bit sums are exact integers on both; only the one division
//     may round apart (the shader's division is not correctly rounded).
//   gaussian_derivatives: 2e-6 — cv::sepFilter2D sums symmetric taps pairwise and in SIMD
//     order, the shader tap by tap; the squares double the relative rounding.
//   disparity: 1e-6 — the same sums of squared differences in the same order give the same
//     shifts; D = d·W_k / (R·W_0) is one division.
//   fovea_saliency: 1e-6 — the same sums in the same order; w / max is a division again.
inline constexpr double exact_tolerance = 1e-6, normalize_tolerance = 1e-4, surprise_tolerance = 1e-4, surprise_floor_bits = 1e-5;
inline constexpr double fovea_tolerance = 1e-6, derivative_tolerance = 2e-6, disparity_tolerance = 1e-6, fovea_saliency_tolerance = 1e-6;

// One output of one pass.
struct PassCheck {
    std::string pass;  // pass_name()
    std::string what;  // the output: "level 3", "S", "frame 2", ...
    // max |CPU − Vulkan| over the scale the tolerance is stated on (the CPU map's range, for most)
    double difference = 0;
    double tolerance = 0;
    bool passed() const { return difference <= tolerance; }  // false for NaN too
};

// Every output of `pass` in the runner's frame, after its CPU function has run. Not for surprise,
// whose beliefs need a sequence (check_surprise).
std::vector<PassCheck> check_pass(PassRunner& runner, Pass pass);

// The Itti passes up to saliency on one frame.
std::vector<PassCheck> check_itti_passes(const Config& config, const cv::Mat& frame, int device = -1);

// surprise over a sequence: the CPU pass fed the Vulkan S of every frame, so that its beliefs
// follow the same inputs; one check per frame.
std::vector<PassCheck> check_surprise(const Config& config, const std::vector<cv::Mat>& frames, int device = -1);

// The goncalves passes on two frames of an image, the second shifted (3, 2) pixels for a frame
// difference, each with a right image shifted 6 pixels for the disparity, a fovea centre away
// from the image centre, and region maps and weights that are all non-zero.
class FoveaConformance {
public:
    FoveaConformance(const Config& config, const cv::Mat& image, int device = -1);  // config.model: goncalves
    // The outputs of fovea, gaussian_derivatives (the right image's I^(2) among them), disparity
    // or saliency.
    std::vector<PassCheck> check(Pass pass) const;
    std::vector<PassCheck> check_all() const;

    const FoveaInputs& inputs() const { return inputs_; }
    const cv::Mat& frame() const { return second_; }       // the second frame
    const cv::Mat& first_F() const { return first_F_; }    // F of the first
    const FoveaMaps& maps() const { return *maps_; }       // the Vulkan maps of the second frame

private:
    Config config_;
    cv::Mat second_, right_, first_F_;
    FoveaInputs inputs_;
    std::unique_ptr<FoveaPipeline> pipeline_;  // kept private: another frame through it would overwrite maps()
    const FoveaMaps* maps_ = nullptr;
};

// max − min over all channels; 1 for a flat map.
double value_range(const cv::Mat& map);
// max |a − b| over the range of `reference`; +∞ when their sizes or types differ.
double relative_max_diff(const cv::Mat& reference, const cv::Mat& other);

// A test frame of any size: gradients, a red rectangle, a cyan disc, a white line and seeded
// noise, everything moved by `step` pixels per frame to the right and down (a sequence for
// surprise).
cv::Mat synthetic_frame(cv::Size size, int step = 0);

}  // namespace saccade
