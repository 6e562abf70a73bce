// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The compute pipelines, one per shader in shaders/ (SPIR-V embedded at build time), all with
// the same layout: one storage buffer (the arena) and up to 128 bytes of push constants. Each is
// created, and compiled by the driver, once per device, when the first engine that dispatches it
// asks for it (Gpu::prepare): a device compiles only the kernels of the models in use.
#include <array>
#include <cstdint>
#include <span>
#include <vector>
#include <string_view>

#include "shaders/kernel_list.h"  // generated: SACCADE_VULKAN_KERNELS(X), one X(name) per shaders/*.comp
#include "vulkan/context.hpp"
#include "vulkan/spirv_check.hpp"

namespace saccade::vulkan {

// One kernel per shader in shaders/, named as its file: the list is generated at build time.
enum class Kernel {
#define SACCADE_KERNEL_ENUMERATOR(name) name,
    SACCADE_VULKAN_KERNELS(SACCADE_KERNEL_ENUMERATOR)
#undef SACCADE_KERNEL_ENUMERATOR
};
#define SACCADE_KERNEL_COUNTED(name) +1
inline constexpr std::size_t kernel_count = 0 SACCADE_VULKAN_KERNELS(SACCADE_KERNEL_COUNTED);
#undef SACCADE_KERNEL_COUNTED
// The shaders/ file of each kernel, without .comp.
#define SACCADE_KERNEL_NAME(name) #name,
inline constexpr std::array<std::string_view, kernel_count> kernel_names{SACCADE_VULKAN_KERNELS(SACCADE_KERNEL_NAME)};
#undef SACCADE_KERNEL_NAME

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
    // The layouts, and every kernel's SPIR-V checked and reflected; no pipeline yet.
    explicit Kernels(const Context& context);
    ~Kernels();
    Kernels(const Kernels&) = delete;
    Kernels& operator=(const Kernels&) = delete;

    // Creates the pipelines of `kernels` that do not exist yet and returns those it created. Not
    // thread-safe: Gpu::prepare calls it under its lock.
    std::vector<Kernel> create(std::span<const Kernel> kernels);
    bool created(Kernel kernel) const { return pipelines_[static_cast<std::size_t>(kernel)] != VK_NULL_HANDLE; }
    // Throws saccade::Error for a kernel whose pipeline was not created: its engine does not list it.
    VkPipeline pipeline(Kernel kernel) const;
    // The kernel's workgroup size, as its SPIR-V declares it (normalize's default: see
    // normalize_group_size() in kernels.cpp).
    const LocalSize& local_size(Kernel kernel) const { return local_sizes_[static_cast<std::size_t>(kernel)]; }
    // The bytes of the kernel's push-constant block, as its SPIR-V declares it.
    uint32_t push_constant_bytes(Kernel kernel) const { return push_bytes_[static_cast<std::size_t>(kernel)]; }
    VkPipelineLayout layout() const { return layout_; }
    VkDescriptorSetLayout set_layout() const { return set_layout_; }

private:
    VkDevice device_;
    uint32_t normalize_group_size_;  // normalize's workgroup size on this device
    VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    std::array<VkPipeline, kernel_count> pipelines_{};
    std::array<LocalSize, kernel_count> local_sizes_{};
    std::array<uint32_t, kernel_count> push_bytes_{};
};

}  // namespace saccade::vulkan
