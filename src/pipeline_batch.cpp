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
            throw Error("PipelineBatch: model " + to_string(config.model) + " runs one FoveaPipeline per stream; model itti expected");
        const auto make_cpu = [&] { return make_cpu_engine(config, options); };
        ChosenEngine<IttiEngine> first = choose_engine(requested, [&] { return make_vulkan_engine(config, options); }, make_cpu);
        backend = first.backend;
        notice = first.notice;
        engines.push_back(std::move(first.engine));
        for (int i = 1; i < streams; ++i)
            engines.push_back(backend == Backend::vulkan ? make_vulkan_engine(config, options) : make_cpu());
        converted.resize(streams);
        inputs.resize(streams);
    }

    // The streams' maps: on Vulkan in one submission. After a lost device under
    // Backend::automatic every stream goes on on the CPU (its beliefs start anew, the device's
    // are gone) with the frames that were lost with the device, and the notice says so once.
    std::vector<const Maps*> process() {
        return with_cpu_fallback(
            requested,
            [&] {
                if (backend == Backend::vulkan) {
                    std::vector<IttiEngine*> vulkan;
                    for (const auto& engine : engines) vulkan.push_back(engine.get());
                    return process_vulkan_batch(vulkan, inputs);
                }
                std::vector<const Maps*> maps;
                for (std::size_t i = 0; i < engines.size(); ++i) maps.push_back(&engines[i]->process(inputs[i]));
                return maps;
            },
            [&](const DeviceLost& lost) {
                for (auto& engine : engines) engine = make_cpu_engine(config, options);
                backend = Backend::cpu;
                notice = device_lost_notice(lost);
            });
    }

    Config config;
    Backend requested;
    PipelineOptions options;
    Backend backend;  // that runs: cpu or vulkan
    std::string notice;
    std::vector<std::unique_ptr<IttiEngine>> engines;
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
    return batch.process();
}

void PipelineBatch::reset() {
    for (const auto& engine : impl_->engines) engine->reset();
}
int PipelineBatch::streams() const { return static_cast<int>(impl_->engines.size()); }
Backend PipelineBatch::backend() const { return impl_->backend; }
const std::string& PipelineBatch::notice() const { return impl_->notice; }

}  // namespace saccade
