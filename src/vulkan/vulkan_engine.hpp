// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Vulkan backend: passes 1–8 of the pass table as compute shaders on one device, every plane
// of a frame in one arena (frame_layout.hpp), all passes recorded once per frame size into one
// command buffer that each frame submits once. The surprise beliefs stay on the device.
#include <memory>

#include "engine.hpp"
#include "frame_surround.hpp"
#include "vulkan/arena.hpp"
#include "vulkan/frame_layout.hpp"
#include "vulkan/gpu.hpp"
#include "vulkan/pass_timer.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

class VulkanEngine final : public IttiEngine {
public:
    VulkanEngine(const Config& config, const PipelineOptions& options, PlaneReuse reuse = PlaneReuse::dead_planes);
    const Maps& process(const cv::Mat& bgr) override;
    void reset() override;
    std::size_t device_memory_bytes() const override { return arena_ ? std::size_t{arena_->words()} * 4 : 0; }
    // The weights are push constants of the saliency pass: a change re-records the frame's commands.
    void set_weights(const WeightsConfig& weights) override;

    // process() in two halves around the submission, for a batch of engines on one device that
    // goes to it in one submission: stage() uploads the frame, collect() finishes the frame
    // after the device has run commands().
    void stage(const cv::Mat& bgr);
    VkCommandBuffer commands() const { return recorder_->commands(); }
    const Maps& collect();
    const Gpu& gpu() const { return *gpu_; }

    // For the conformance tests (with PlaneReuse::none): the last frame's planes. download_all() brings the whole arena
    // to the host (a copy only where the arena is staged); plane() wraps one of them (CV_32FC4
    // for the vec4 planes).
    void download_all();
    cv::Mat plane(uint32_t offset, cv::Size size, int type = CV_32F) const;
    const FrameLayout& layout() const { return *layout_; }
    bool staged() const { return arena_ && arena_->staged(); }
    const Context& context() const { return gpu_->context; }

private:
    void allocate(cv::Size input);
    void write_constants();
    void record();
    void upload(const cv::Mat& bgr);

    Config config_;
    PipelineOptions options_;
    PlaneReuse reuse_;
    std::shared_ptr<Gpu> gpu_;
    std::unique_ptr<FrameLayout> layout_;
    std::unique_ptr<Arena> arena_;
    std::unique_ptr<Recorder> recorder_;  // after arena_: destroyed before it
    PassTimer timer_;
    FrameSurround surround_;  // the frame the device takes
    bool primed_ = false;
    long frame_index_ = 0;
    Maps maps_;
};

}  // namespace saccade::vulkan
