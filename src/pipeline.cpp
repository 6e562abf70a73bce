#include "saccade/pipeline.hpp"

#include "engine.hpp"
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

class Pipeline::Implementation {
public:
    Implementation(const Config& config, Backend requested, const PipelineOptions& options) : config(config) {
        if (requested == Backend::automatic) {
            try {
                engine = make_vulkan_engine(config, options);
                backend = Backend::vulkan;
            } catch (const Error& error) {
                notice = std::string("no usable Vulkan device, using the CPU backend (") + error.what() + ")";
            }
        } else if (requested == Backend::vulkan) {
            engine = make_vulkan_engine(config, options);
            backend = Backend::vulkan;
        }
        if (!engine) engine = make_cpu_engine(config, options);
    }

    Config config;
    Backend backend = Backend::cpu;
    std::string notice;
    std::unique_ptr<Engine> engine;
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
    return impl_->engine->process(as_bgr8(frame, impl_->config, impl_->converted));
}

void Pipeline::reset() { impl_->engine->reset(); }
Backend Pipeline::backend() const { return impl_->backend; }
const std::string& Pipeline::notice() const { return impl_->notice; }
const Config& Pipeline::config() const { return impl_->config; }

}  // namespace saccade
