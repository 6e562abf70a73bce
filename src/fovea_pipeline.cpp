// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/fovea_pipeline.hpp"

#include "engine.hpp"
#include "fovea_inputs.hpp"
#include "frame_input.hpp"
#include "saccade/error.hpp"

namespace saccade {

namespace {

ChosenEngine<FoveaEngine> make_goncalves_engine(const Config& config, Backend requested, const PipelineOptions& options) {
    if (config.model != Model::goncalves)
        throw Error("FoveaPipeline: model " + to_string(config.model) + " runs in saccade::Pipeline (saccade/pipeline.hpp)");
    return choose_engine(requested, [&] { return make_vulkan_fovea_engine(config, options); }, [&] { return make_cpu_fovea_engine(config); });
}

}  // namespace

class FoveaPipeline::Implementation {
public:
    Implementation(const Config& config, Backend requested, const PipelineOptions& options)
        : config(config), requested(requested), chosen(make_goncalves_engine(config, requested, options)) {}

    // After a lost device under Backend::automatic the frame runs again on the CPU, without the
    // previous frame: its ΔF is 0.
    const FoveaMaps& process(const cv::Mat& bgr, const FoveaInputs& inputs) {
        return with_cpu_fallback(
            requested, [&]() -> const FoveaMaps& { return chosen.engine->process(bgr, inputs); },
            [&](const DeviceLost& lost) { chosen = {make_cpu_fovea_engine(config), Backend::cpu, device_lost_notice(lost)}; });
    }

    Config config;
    Backend requested;
    ChosenEngine<FoveaEngine> chosen;
    cv::Mat converted, converted_right;
    FoveaInputs stereo;  // the caller's inputs with the right image as BGR8
};

FoveaPipeline::FoveaPipeline(const Config& config, Backend backend, PipelineOptions options) {
    validate(config);
    impl_ = std::make_unique<Implementation>(config, backend, options);
}

FoveaPipeline::~FoveaPipeline() = default;
FoveaPipeline::FoveaPipeline(FoveaPipeline&&) noexcept = default;
FoveaPipeline& FoveaPipeline::operator=(FoveaPipeline&&) noexcept = default;

const FoveaMaps& FoveaPipeline::process(const cv::Mat& frame, const FoveaInputs& inputs) {
    Implementation& p = *impl_;
    const cv::Mat& bgr = as_bgr8(frame, p.config, p.converted);
    const FoveaInputs* used = &inputs;
    if (!inputs.right.empty()) {
        check_right(inputs.right, frame);
        p.stereo = inputs;
        p.stereo.right = as_bgr8(inputs.right, p.config, p.converted_right);
        used = &p.stereo;
    }
    return naming_out_of_memory(bgr, [&]() -> const FoveaMaps& { return p.process(bgr, *used); });
}

void FoveaPipeline::reset() { impl_->chosen.engine->reset(); }
std::size_t FoveaPipeline::device_memory_bytes() const { return impl_->chosen.engine->device_memory_bytes(); }
Backend FoveaPipeline::backend() const { return impl_->chosen.backend; }
const std::string& FoveaPipeline::notice() const { return impl_->chosen.notice; }
const Config& FoveaPipeline::config() const { return impl_->config; }

}  // namespace saccade
