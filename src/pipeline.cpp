// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/pipeline.hpp"

#include <malloc.h>

#include <utility>

#include "engine.hpp"
#include "fovea_inputs.hpp"
#include "frame_input.hpp"
#include "saccade/error.hpp"

namespace saccade {

std::string to_string(Backend backend) {
    switch (backend) {
        case Backend::cpu: return "cpu";
        case Backend::vulkan: return "vulkan";
        case Backend::automatic: return "auto";
    }
    return "unknown";
}

Backend parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::cpu;
    if (name == "vulkan") return Backend::vulkan;
    if (name == "auto") return Backend::automatic;
    throw Error("unknown backend '" + name + "': cpu, vulkan or auto expected");
}

ChosenEngine make_engine(const Config& config, Backend requested, const PipelineOptions& options) {
    ChosenEngine chosen;
    if (requested == Backend::automatic) {
        try {
            chosen.engine = make_vulkan_engine(config, options);
            chosen.backend = Backend::vulkan;
        } catch (const Error& error) {
            chosen.notice = std::string("no usable Vulkan device, using the CPU backend (") + error.what() + ")";
        }
    } else if (requested == Backend::vulkan) {
        chosen.engine = make_vulkan_engine(config, options);
        chosen.backend = Backend::vulkan;
    }
    if (!chosen.engine) chosen.engine = make_cpu_engine(config, options);
    return chosen;
}

ChosenEngine cpu_engine_after(const DeviceLost& lost, const Config& config, const PipelineOptions& options) {
    return {make_cpu_engine(config, options), Backend::cpu,
            std::string("the Vulkan device was lost, continuing on the CPU backend (") + lost.what() + ")"};
}

namespace {
Error out_of_memory(const cv::Mat& frame) {
    return Error("frame " + std::to_string(frame.cols) + "×" + std::to_string(frame.rows) + ": out of memory allocating its maps");
}
}  // namespace

class Pipeline::Implementation {
public:
    Implementation(const Config& config, Backend requested, const PipelineOptions& options)
        : config(config), requested(requested), options(options), chosen(make_engine(config, requested, options)),
          weights(config.weights) {}

    Config config;
    cv::Size size;  // of the last frame
    Backend requested;
    PipelineOptions options;
    ChosenEngine chosen;
    WeightsConfig weights;  // in use: config.weights or the last set_weights()
    cv::Mat converted, converted_right;
    FoveaInputs stereo;  // the caller's inputs with the right image as BGR8
};

Pipeline::Pipeline(const Config& config, Backend backend, PipelineOptions options) {
    validate(config);
    impl_ = std::make_unique<Implementation>(config, backend, options);
}

Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

const Maps& Pipeline::process(const cv::Mat& frame) {
    Implementation& p = *impl_;
    if (p.config.model == Model::goncalves) return process(frame, FoveaInputs{});
    const cv::Mat& bgr = as_bgr8(frame, p.config, p.converted);
    try {
        const Maps& maps = p.chosen.engine->process(bgr);
        // A new frame size freed the old size's buffers; glibc keeps such blocks in its heap (its
        // mmap threshold rises to their size), where the other size's blocks fragment it: a
        // video whose size alternated every 500 frames grew by 5.5 MiB in 3,000 frames (scripts/soak).
        // Given back here, once a change.
        if (std::exchange(p.size, bgr.size()) != bgr.size()) malloc_trim(0);
        return maps;
    } catch (const DeviceLost& lost) {
        if (p.requested != Backend::automatic) throw;
        // The frame is run again on the CPU; its surprise beliefs start anew from it.
        p.chosen = cpu_engine_after(lost, p.config, p.options);
        p.chosen.engine->set_weights(p.weights);
        return p.chosen.engine->process(bgr);
    } catch (const std::bad_alloc&) {
        throw out_of_memory(bgr);
    } catch (const cv::Exception& e) {  // cv::Mat's allocation failing
        if (e.code != cv::Error::StsNoMem) throw;
        throw out_of_memory(bgr);
    }
}

const Maps& Pipeline::process(const cv::Mat& frame, const FoveaInputs& inputs) {
    if (impl_->config.model != Model::goncalves)
        throw Error("Pipeline::process: fovea inputs are for model goncalves, the configuration's model is " +
                    to_string(impl_->config.model));
    Implementation& p = *impl_;
    const cv::Mat& bgr = as_bgr8(frame, p.config, p.converted);
    if (inputs.right.empty()) {
        p.chosen.engine->set_fovea_inputs(inputs);
    } else {
        check_right(inputs.right, frame);
        p.stereo = inputs;
        p.stereo.right = as_bgr8(inputs.right, p.config, p.converted_right);
        p.chosen.engine->set_fovea_inputs(p.stereo);
    }
    return p.chosen.engine->process(bgr);
}

void Pipeline::set_weights(const WeightsConfig& weights) {
    if (impl_->config.model != Model::itti)
        throw Error("Pipeline::set_weights: the weights w_f are model itti's; model " + to_string(impl_->config.model) +
                    " takes its weights with each frame");
    Config biased = impl_->config;
    biased.weights = weights;
    validate(biased);
    impl_->chosen.engine->set_weights(weights);
    impl_->weights = weights;
}

const WeightsConfig& Pipeline::weights() const { return impl_->weights; }

void Pipeline::reset() { impl_->chosen.engine->reset(); }
std::size_t Pipeline::device_memory_bytes() const { return impl_->chosen.engine->device_memory_bytes(); }
Backend Pipeline::backend() const { return impl_->chosen.backend; }
const std::string& Pipeline::notice() const { return impl_->chosen.notice; }
const Config& Pipeline::config() const { return impl_->config; }

}  // namespace saccade
