// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Each pass of the pass table alone, on both backends, on one frame. The Vulkan backend runs the
// frame and its arena is brought to the host; each pass's CPU reference function then runs on the
// Vulkan planes that are that pass's inputs, so that a pass is judged alone and differences do
// not accumulate, and its outputs lie beside the Vulkan pass's outputs of the same inputs. The
// conformance tests (tests/test_vulkan_passes.cpp) compare the two; the per-pass benchmarks
// (bench/bench_each_pass.cpp) time run_cpu() and take each Vulkan pass's time from its timestamps.
// Not part of the installed library: tests and benchmarks link it.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "cpu/passes.hpp"
#include "pass_table.hpp"
#include "saccade/config.hpp"
#include "vulkan/vulkan_engine.hpp"

namespace saccade {

// One output map of a pass.
struct PassOutput {
    std::string what;  // "level 3", "θ 2 at level 4", "feature map 7 (RG 3-6)", "Ō", ...
    cv::Mat vulkan;    // the Vulkan pass's output, in its arena
    cv::Mat input;     // the CPU function's (first) input: the Vulkan plane it reads
    cv::Mat cpu;       // the CPU function's output, after run_cpu
};

class PassRunner {
public:
    // Throws saccade::Error when no Vulkan device is usable. device: as PipelineOptions::device.
    PassRunner(const Config& config, const cv::Mat& bgr, int device = -1);
    PassRunner(const PassRunner&) = delete;  // the passes' functions point into it
    PassRunner& operator=(const PassRunner&) = delete;

    // The CPU function of `pass` on each of its inputs in this frame; the outputs' buffers are
    // reused from the second call on. surprise: the first call sees no previous frame (LS = 0),
    // later ones the same S again.
    void run_cpu(Pass pass);
    const std::vector<PassOutput>& outputs(Pass pass) const { return passes_[index(pass)].outputs; }

    // The frame through the Vulkan backend again (its passes depend on one another: none runs
    // alone) and `pass`'s device time in it, from the timestamps; 0 without timestamps.
    double run_vulkan(Pass pass);

    const vulkan::FrameLayout& layout() const { return engine_.layout(); }
    cv::Mat plane(uint32_t offset, int level) const { return engine_.plane(offset, layout().sizes[level]); }
    // The device keeps the pyramid and the Gabor energies as vec4 planes ((I, RG, BY, 0), four θ
    // at a time); these are copies as the CPU keeps them. Pyramid level `level`: CV_32FC3
    // (I, RG, BY), empty for level 0 where it is not on the device (FrameLayout::level0_on_device);
    // channel `c` of it alone; θ's energy at `level`.
    const cv::Mat& pyramid(int level) const { return pyramid_[level]; }
    cv::Mat channel(int level, int c) const;
    cv::Mat gabor(int level, int theta) const;
    // Feature map k at its centre level, as the device made it.
    cv::Mat feature(int k) const;
    // N(·) of feature map k at the map level as the device applies it: ((v − lo)·scale)·factor
    // of its plane at the map level, with the coefficients that its normalize pass left in the
    // map's feature-table entry.
    cv::Mat normalised(int k) const;
    int center_of(int k) const { return layout().pairs[k % layout().pairs.size()].center; }
    cv::Mat map_plane(uint32_t offset) const { return engine_.plane(offset, layout().map_size()); }

private:
    struct Stage {
        std::vector<PassOutput> outputs;
        std::vector<std::function<void(const cv::Mat& input, cv::Mat& out)>> compute;  // one per output
    };
    static std::size_t index(Pass pass) { return static_cast<std::size_t>(pass); }
    void add(Pass pass, std::string what, cv::Mat vulkan, cv::Mat input,
             std::function<void(const cv::Mat& input, cv::Mat& out)> compute);
    void add_across_scale_sums();
    cv::Mat quads(uint32_t offset, int level) const;  // a vec4 plane as CV_32FC4

    Config config_;
    cv::Mat bgr_;
    vulkan::VulkanEngine engine_;
    std::vector<cv::Mat> pyramid_;
    std::vector<cv::Mat> reduced_;     // each feature map at the map level, before N(·)
    std::vector<cv::Mat> normalised_;  // never resized once filled: across_scale_sum's inputs point at them
    model::GaborKernels kernels_;
    cpu::SurpriseState beliefs_;
    std::array<Stage, itti_passes.size()> passes_;
};

}  // namespace saccade
