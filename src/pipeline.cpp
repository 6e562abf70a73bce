// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/pipeline.hpp"

#include <malloc.h>

#include <utility>

#include "engine.hpp"
#include "frame_input.hpp"
#include "saccade/error.hpp"

namespace saccade {

namespace {

ChosenEngine<IttiEngine> make_itti_engine(const Config& config, Backend requested, const PipelineOptions& options) {
    if (config.model != Model::itti)
        throw Error("Pipeline: model " + to_string(config.model) + " runs in saccade::FoveaPipeline (saccade/fovea_pipeline.hpp)");
    return choose_engine(requested, [&] { return make_vulkan_engine(config, options); }, [&] { return make_cpu_engine(config, options); });
}

}  // namespace

class Pipeline::Implementation {
public:
    Implementation(const Config& config, Backend requested, const PipelineOptions& options)
        : config(config), requested(requested), options(options), chosen(make_itti_engine(config, requested, options)),
          weights(config.weights) {}

    // The frame's maps; after a lost device under Backend::automatic the frame runs again on
    // the CPU, whose surprise beliefs start anew from it.
    const Maps& process(const cv::Mat& bgr) {
        return with_cpu_fallback(
            requested, [&]() -> const Maps& { return chosen.engine->process(bgr); },
            [&](const DeviceLost& lost) {
                chosen = {make_cpu_engine(config, options), Backend::cpu, device_lost_notice(lost)};
                chosen.engine->set_weights(weights);
            });
    }

    Config config;
    cv::Size size;  // of the last frame
    Backend requested;
    PipelineOptions options;
    ChosenEngine<IttiEngine> chosen;
    WeightsConfig weights;  // in use: config.weights or the last set_weights()
    cv::Mat converted;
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
    const cv::Mat& bgr = as_bgr8(frame, p.config, p.converted);
    return naming_out_of_memory(bgr, [&]() -> const Maps& {
        const Maps& maps = p.process(bgr);
        // A new frame size freed the old size's buffers; glibc keeps such blocks in its heap (its
        // mmap threshold rises to their size), where the other size's blocks fragment it: a
        // video whose size alternated every 500 frames grew by 5.5 MiB in 3,000 frames (scripts/soak).
        // Given back here, once a change.
        if (std::exchange(p.size, bgr.size()) != bgr.size()) malloc_trim(0);
        return maps;
    });
}

void Pipeline::set_weights(const WeightsConfig& weights) {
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
