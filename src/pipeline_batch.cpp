// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "engine.hpp"
#include "frame_input.hpp"
#include "saccade/error.hpp"
#include "saccade/pipeline.hpp"

namespace saccade {

class PipelineBatch::Implementation {
public:
    Implementation(const Config& config, int streams, Backend requested, const PipelineOptions& options)
        : config(config), requested(requested), options(options) {
        if (streams < 1) throw Error("PipelineBatch: at least one stream expected, got " + std::to_string(streams));
        if (config.model != Model::itti)
            throw Error("PipelineBatch: model " + to_string(config.model) + " runs one Pipeline per stream; model itti expected");
        ChosenEngine first = make_engine(config, requested, options);
        backend = first.backend;
        notice = first.notice;
        engines.push_back(std::move(first.engine));
        for (int i = 1; i < streams; ++i) engines.push_back(make_engine(config, backend, options).engine);
        converted.resize(streams);
        inputs.resize(streams);
    }

    // Backend::automatic after a lost device: every stream goes on on the CPU (its beliefs start
    // anew, the device's are gone), and the notice says so once for the batch.
    void continue_on_cpu(const DeviceLost& lost) {
        for (auto& engine : engines) {
            ChosenEngine cpu = cpu_engine_after(lost, config, options);
            engine = std::move(cpu.engine);
            notice = std::move(cpu.notice);
        }
        backend = Backend::cpu;
    }

    Config config;
    Backend requested;
    PipelineOptions options;
    Backend backend;  // that runs: cpu or vulkan
    std::string notice;
    std::vector<std::unique_ptr<Engine>> engines;
    std::vector<cv::Mat> converted, inputs;
};

PipelineBatch::PipelineBatch(const Config& config, int streams, Backend backend, PipelineOptions options) {
    validate(config);
    impl_ = std::make_unique<Implementation>(config, streams, backend, options);
}

PipelineBatch::~PipelineBatch() = default;
PipelineBatch::PipelineBatch(PipelineBatch&&) noexcept = default;
PipelineBatch& PipelineBatch::operator=(PipelineBatch&&) noexcept = default;

std::vector<const Maps*> PipelineBatch::process(const std::vector<cv::Mat>& frames) {
    Implementation& batch = *impl_;
    if (frames.size() != batch.engines.size())
        throw Error("PipelineBatch: " + std::to_string(frames.size()) + " frames for " +
                    std::to_string(batch.engines.size()) + " streams");
    // Every frame is checked before any stream runs, so that a bad one leaves all beliefs as they were.
    for (std::size_t i = 0; i < frames.size(); ++i) {
        try {
            batch.inputs[i] = as_bgr8(frames[i], batch.config, batch.converted[i]);
        } catch (const Error& error) {
            throw Error("stream " + std::to_string(i) + ": " + error.what());
        }
    }
    if (batch.backend == Backend::vulkan) {
        std::vector<Engine*> engines;
        for (const auto& engine : batch.engines) engines.push_back(engine.get());
        try {
            return process_vulkan_batch(engines, batch.inputs);
        } catch (const DeviceLost& lost) {
            if (batch.requested != Backend::automatic) throw;
            batch.continue_on_cpu(lost);  // and the frames that were lost with the device run again there
        }
    }
    std::vector<const Maps*> maps;
    for (std::size_t i = 0; i < batch.engines.size(); ++i) maps.push_back(&batch.engines[i]->process(batch.inputs[i]));
    return maps;
}

void PipelineBatch::reset() {
    for (const auto& engine : impl_->engines) engine->reset();
}
int PipelineBatch::streams() const { return static_cast<int>(impl_->engines.size()); }
Backend PipelineBatch::backend() const { return impl_->backend; }
const std::string& PipelineBatch::notice() const { return impl_->notice; }

}  // namespace saccade
