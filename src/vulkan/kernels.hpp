#pragma once
// The compute pipelines, one per shader in shaders/ (SPIR-V embedded at build time), all with
// the same layout: one storage buffer (the arena) and up to 128 bytes of push constants.
// Created, and compiled by the driver, once per device at start-up.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "vulkan/context.hpp"

namespace saccade::vulkan {

enum class Kernel {
    channels_max,
    channels,
    pyr_down,
    gabor,
    center_surround,
    normalize,
    across_scale_sum,
    across_scale_sum_orientation,
    saliency,
    surprise,
    special_functions_probe,
};
inline constexpr std::size_t kernel_count = 11;
// The shaders/ file of each kernel, without .comp.
inline constexpr std::array<std::string_view, kernel_count> kernel_names{
    "channels_max", "channels", "pyr_down", "gabor", "center_surround", "normalize", "across_scale_sum",
    "across_scale_sum_orientation", "saliency", "surprise", "special_functions_probe"};

std::span<const uint32_t> spirv(Kernel kernel);

class Kernels {
public:
    explicit Kernels(const Context& context);
    ~Kernels();
    Kernels(const Kernels&) = delete;
    Kernels& operator=(const Kernels&) = delete;

    VkPipeline pipeline(Kernel kernel) const { return pipelines_[static_cast<std::size_t>(kernel)]; }
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout set_layout() const { return set_layout_; }

private:
    VkDevice device_;
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    std::array<VkPipeline, kernel_count> pipelines_{};
};

}  // namespace saccade::vulkan
