// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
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
    channels_pyr_down,
    pyr_down,
    gabor_rows,
    gabor_columns,
    center_surround,
    reduce_maps,
    normalize,
    across_scale_sum,
    across_scale_sum_orientation,
    saliency,
    surprise,
    special_functions_probe,
    fovea,
    gaussian_derivatives,
    disparity,
    salience,
};
inline constexpr std::size_t kernel_count = 18;
// The shaders/ file of each kernel, without .comp.
inline constexpr std::array<std::string_view, kernel_count> kernel_names{
    "channels_max", "channels", "channels_pyr_down", "pyr_down", "gabor_rows", "gabor_columns", "center_surround",
    "reduce_maps", "normalize", "across_scale_sum", "across_scale_sum_orientation", "saliency", "surprise", "special_functions_probe",
    "fovea", "gaussian_derivatives", "disparity", "salience"};

std::span<const uint32_t> spirv(Kernel kernel);

// The descriptor set: the arena, bound as shaders/common.glsl declares it.
inline constexpr std::array<VkDescriptorType, 4> arena_bindings{
    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,        // 0: words, written (and read where coherent)
    VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,  // 1: words, read
    VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,        // 2: vec4s, written
    VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER,  // 3: vec4s, read
};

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
