// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/kernels.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <string>

#include "saccade/error.hpp"
#include "saccade_layout.h"

// Generated at build time (src/CMakeLists.txt): glslangValidator's uint32_t array spirv_<name>
// for every shader.
#include "shaders/kernel_spirv.h"

namespace saccade::vulkan {

namespace {

constexpr uint32_t push_constant_range_bytes = 128;  // the minimum every device guarantees

// The workgroup size of normalize, which reduces each feature map in a workgroup of its own
// (shaders/normalize.glsl). A CPU device runs a workgroup's invocations one SIMD batch (a
// subgroup) after another on one thread, and each barrier of the reductions switches between the
// batches, so there the group is two subgroups (lavapipe at 640 × 480: normalize 0.90–0.94 ms
// with 64, 0.69–0.71 with 16); on a GPU, SACCADE_REDUCTION_GROUP_SIZE. With one subgroup (8) the
// iterative N(·) differed from the CPU's on lavapipe, for a reason not found; so did that of the
// kernels that reduce in a single workgroup (saliency, surprise, across_scale_sum_orientation)
// with 16, and they keep the default.
uint32_t normalize_group_size(const Context& context) {
    constexpr uint32_t gpu_size = SACCADE_REDUCTION_GROUP_SIZE;
    if (context.properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU) return gpu_size;
    VkPhysicalDeviceSubgroupProperties subgroup{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &subgroup;
    vk.vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
    // The tree reductions halve the group: a power of two.
    return std::clamp(2 * std::bit_floor(subgroup.subgroupSize), 2u, gpu_size);
}

}  // namespace

std::span<const uint32_t> spirv(Kernel kernel) {
#define SACCADE_KERNEL_SPIRV(name) std::span<const uint32_t>(spirv_##name),
    static constexpr std::array<std::span<const uint32_t>, kernel_count> table{SACCADE_VULKAN_KERNELS(SACCADE_KERNEL_SPIRV)};
#undef SACCADE_KERNEL_SPIRV
    return table[static_cast<std::size_t>(kernel)];
}

Kernels::Kernels(const Context& context) : device_(context.device()), normalize_group_size_(normalize_group_size(context)) {
    // The arena four times (shaders/common.glsl): storage buffers of words and of vec4s for
    // writing, texel buffers of words and of vec4s for reading.
    std::array<VkDescriptorSetLayoutBinding, arena_bindings.size()> arena{};
    for (uint32_t binding = 0; binding < arena.size(); ++binding)
        arena[binding] = {binding, arena_bindings[binding], 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = static_cast<uint32_t>(arena.size());
    set_info.pBindings = arena.data();
    check(vk.vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout_), "creating the descriptor set layout");
    const VkPushConstantRange push{VK_SHADER_STAGE_COMPUTE_BIT, 0, push_constant_range_bytes};
    VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout_info.setLayoutCount = 1;
    layout_info.pSetLayouts = &set_layout_;
    layout_info.pushConstantRangeCount = 1;
    layout_info.pPushConstantRanges = &push;
    check(vk.vkCreatePipelineLayout(device_, &layout_info, nullptr, &layout_), "creating the pipeline layout");
    for (std::size_t k = 0; k < kernel_count; ++k) {
        const auto code = spirv(static_cast<Kernel>(k));
        check_spirv(code, kernel_names[k]);
        local_sizes_[k] = vulkan::local_size(code, kernel_names[k]);
        push_bytes_[k] = vulkan::push_constant_bytes(code, kernel_names[k]);
    }
}

std::vector<Kernel> Kernels::create(std::span<const Kernel> kernels) {
    std::vector<Kernel> made;
    for (const Kernel kernel : kernels) {
        if (created(kernel)) continue;
        const auto code = spirv(kernel);
        VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        module_info.codeSize = code.size_bytes();
        module_info.pCode = code.data();
        VkShaderModule module = VK_NULL_HANDLE;
        check(vk.vkCreateShaderModule(device_, &module_info, nullptr, &module), "creating a shader module");
        VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        const VkSpecializationMapEntry entry{SACCADE_REDUCTION_GROUP_SIZE_ID, 0, sizeof(uint32_t)};
        const VkSpecializationInfo specialization{1, &entry, sizeof(uint32_t), &normalize_group_size_};
        info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, module,
                      "main", kernel == Kernel::normalize ? &specialization : nullptr};
        info.layout = layout_;
        const VkResult result =
            vk.vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, &pipelines_[static_cast<std::size_t>(kernel)]);
        vk.vkDestroyShaderModule(device_, module, nullptr);
        check(result, "creating a compute pipeline");
        made.push_back(kernel);
    }
    return made;
}

VkPipeline Kernels::pipeline(Kernel kernel) const {
    if (!created(kernel))
        throw Error("the Vulkan kernel " + std::string(kernel_names[static_cast<std::size_t>(kernel)]) +
                    " was dispatched before it was prepared (its pass unit does not list it)");
    return pipelines_[static_cast<std::size_t>(kernel)];
}

Kernels::~Kernels() {
    for (VkPipeline pipeline : pipelines_)
        if (pipeline) vk.vkDestroyPipeline(device_, pipeline, nullptr);
    if (layout_) vk.vkDestroyPipelineLayout(device_, layout_, nullptr);
    if (set_layout_) vk.vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
}

}  // namespace saccade::vulkan
