// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a backend implements behind saccade::Pipeline: passes 1–8 on one 8-bit BGR frame.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "saccade/error.hpp"
#include "saccade/maps.hpp"
#include "saccade/pipeline.hpp"

namespace saccade {

class Engine {
public:
    virtual ~Engine() = default;
    // bgr: CV_8UC3 of at least config.min_frame_side() on each side (checked by the Pipeline).
    virtual const Maps& process(const cv::Mat& bgr) = 0;
    virtual void reset() = 0;
    // The device memory that the frame's planes take; the CPU engine holds none.
    virtual std::size_t device_memory_bytes() const { return 0; }
    // The goncalves model's per-frame parameters for the next process() (checked by the engine);
    // the Itti engines have none, and Pipeline gives them none.
    virtual void set_fovea_inputs(const FoveaInputs& inputs) { (void)inputs; }
    // The Itti model's w_f from the next frame on (the top-down bias); checked by the Pipeline.
    virtual void set_weights(const WeightsConfig& weights) { (void)weights; }
};

// Both for config.model: the Itti engines or the fovea engines (model goncalves).
std::unique_ptr<Engine> make_cpu_engine(const Config& config, const PipelineOptions& options);
// Throws saccade::Error when no Vulkan device is usable.
std::unique_ptr<Engine> make_vulkan_engine(const Config& config, const PipelineOptions& options);
std::unique_ptr<Engine> make_cpu_fovea_engine(const Config& config);
std::unique_ptr<Engine> make_vulkan_fovea_engine(const Config& config, const PipelineOptions& options);
// The engine for a requested backend: Backend::automatic takes Vulkan where a device works and
// else the CPU, with the reason in `notice`.
struct ChosenEngine {
    std::unique_ptr<Engine> engine;
    Backend backend = Backend::cpu;  // cpu or vulkan
    std::string notice;
};
ChosenEngine make_engine(const Config& config, Backend requested, const PipelineOptions& options);
// What Backend::automatic goes on with when the Vulkan device is lost: a CPU engine (whose
// surprise beliefs start anew: the device's are gone with it) and the one-line notice that says so.
ChosenEngine cpu_engine_after(const DeviceLost& lost, const Config& config, const PipelineOptions& options);

// One frame for each engine, all made by make_vulkan_engine with the same device: every
// engine's commands go to the device in one submission.
std::vector<const Maps*> process_vulkan_batch(const std::vector<Engine*>& engines, const std::vector<cv::Mat>& frames);

}  // namespace saccade
