// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a backend implements behind each model's pipeline, and what the pipelines share: the
// choice of backend and Backend::automatic's fallback to the CPU when the device is lost.
#include <cstddef>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/backend.hpp"
#include "saccade/config.hpp"
#include "saccade/error.hpp"
#include "saccade/fovea.hpp"
#include "saccade/maps.hpp"

namespace saccade {

// Both models' engines take one CV_8UC3 frame, checked and converted by the pipeline.
class Engine {
public:
    virtual ~Engine() = default;
    virtual void reset() = 0;
    // The device memory that the frame's planes take; the CPU engines hold none.
    virtual std::size_t device_memory_bytes() const { return 0; }
};

// The Itti model: passes 1–8 (saccade::Pipeline). bgr is at least config.min_frame_side() on
// each side.
class IttiEngine : public Engine {
public:
    virtual const Maps& process(const cv::Mat& bgr) = 0;
    // w_f from the next frame on (the top-down bias); checked by the Pipeline.
    virtual void set_weights(const WeightsConfig& weights) = 0;
};

// The goncalves model (saccade::FoveaPipeline); the engine checks the inputs.
class FoveaEngine : public Engine {
public:
    virtual const FoveaMaps& process(const cv::Mat& bgr, const FoveaInputs& inputs) = 0;
};

// The Vulkan engines throw saccade::Error when no Vulkan device is usable.
std::unique_ptr<IttiEngine> make_cpu_engine(const Config& config, const PipelineOptions& options);
std::unique_ptr<IttiEngine> make_vulkan_engine(const Config& config, const PipelineOptions& options);
std::unique_ptr<FoveaEngine> make_cpu_fovea_engine(const Config& config);
std::unique_ptr<FoveaEngine> make_vulkan_fovea_engine(const Config& config, const PipelineOptions& options);

// One frame for each engine, all made by make_vulkan_engine with the same device: every
// engine's commands go to the device in one submission.
std::vector<const Maps*> process_vulkan_batch(const std::vector<IttiEngine*>& engines, const std::vector<cv::Mat>& frames);

// The engine of one model for a requested backend: Backend::automatic takes Vulkan where a device
// works and else the CPU, with the reason in `notice`.
template <class ModelEngine>
struct ChosenEngine {
    std::unique_ptr<ModelEngine> engine;
    Backend backend = Backend::cpu;  // cpu or vulkan
    std::string notice;
};

std::string no_device_notice(const Error& error);
std::string device_lost_notice(const DeviceLost& lost);

// make_vulkan() and make_cpu() make the model's engine on each backend.
template <class MakeVulkan, class MakeCpu>
auto choose_engine(Backend requested, const MakeVulkan& make_vulkan, const MakeCpu& make_cpu) {
    ChosenEngine<typename decltype(make_cpu())::element_type> chosen;
    if (requested == Backend::automatic) {
        try {
            chosen.engine = make_vulkan();
            chosen.backend = Backend::vulkan;
        } catch (const Error& error) {
            chosen.notice = no_device_notice(error);
        }
    } else if (requested == Backend::vulkan) {
        chosen.engine = make_vulkan();
        chosen.backend = Backend::vulkan;
    }
    if (!chosen.engine) chosen.engine = make_cpu();
    return chosen;
}

// Runs attempt(); where it loses the Vulkan device under Backend::automatic, continue_on_cpu(lost)
// replaces the engines with CPU ones (whose state starts anew: the device's is gone with it) and
// attempt() runs again there. Under Backend::cpu or vulkan the DeviceLost goes to the caller.
template <class Attempt, class ContinueOnCpu>
decltype(auto) with_cpu_fallback(Backend requested, const Attempt& attempt, const ContinueOnCpu& continue_on_cpu) {
    try {
        return attempt();
    } catch (const DeviceLost& lost) {
        if (requested != Backend::automatic) throw;
        continue_on_cpu(lost);
    }
    return attempt();
}

// Runs run(); a failed allocation (std::bad_alloc, or cv::Mat's StsNoMem) becomes a
// saccade::Error that names the frame.
[[noreturn]] void throw_out_of_memory(const cv::Mat& frame);
template <class Run>
decltype(auto) naming_out_of_memory(const cv::Mat& frame, const Run& run) {
    try {
        return run();
    } catch (const std::bad_alloc&) {
        throw_out_of_memory(frame);
    } catch (const cv::Exception& e) {
        if (e.code != cv::Error::StsNoMem) throw;
        throw_out_of_memory(frame);
    }
}

}  // namespace saccade
