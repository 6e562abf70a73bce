// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/recorder.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "saccade/error.hpp"

namespace saccade::vulkan {

Recorder::Recorder(const Gpu& gpu, const Arena& arena) : gpu_(gpu), device_(gpu.context.device()) {
    const std::array<VkDescriptorPoolSize, 2> sizes{
        {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}, {VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, 2}}};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.maxSets = 1;
    pool_info.poolSizeCount = static_cast<uint32_t>(sizes.size());
    pool_info.pPoolSizes = sizes.data();
    check(vk.vkCreateDescriptorPool(device_, &pool_info, nullptr, &descriptor_pool_), "creating a descriptor pool");
    const VkDescriptorSetLayout set_layout = gpu.kernels.set_layout();
    VkDescriptorSetAllocateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    set_info.descriptorPool = descriptor_pool_;
    set_info.descriptorSetCount = 1;
    set_info.pSetLayouts = &set_layout;
    check(vk.vkAllocateDescriptorSets(device_, &set_info, &set_), "allocating a descriptor set");
    const VkDescriptorBufferInfo buffer{arena.buffer(), 0, VK_WHOLE_SIZE};
    const std::array<VkBufferView, 2> views{arena.words_view(), arena.quads_view()};
    std::array<VkWriteDescriptorSet, arena_bindings.size()> writes{};
    for (uint32_t binding = 0; binding < writes.size(); ++binding) {
        writes[binding].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[binding].dstSet = set_;
        writes[binding].dstBinding = binding;
        writes[binding].descriptorCount = 1;
        writes[binding].descriptorType = arena_bindings[binding];
        if (arena_bindings[binding] == VK_DESCRIPTOR_TYPE_STORAGE_BUFFER) writes[binding].pBufferInfo = &buffer;
        else writes[binding].pTexelBufferView = &views[binding / 2];
    }
    vk.vkUpdateDescriptorSets(device_, static_cast<uint32_t>(writes.size()), writes.data(), 0, nullptr);

    VkCommandPoolCreateInfo command_pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    command_pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    command_pool.queueFamilyIndex = gpu.context.queue_family();
    check(vk.vkCreateCommandPool(device_, &command_pool, nullptr, &pool_), "creating a command pool");
    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool_;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    check(vk.vkAllocateCommandBuffers(device_, &allocate, &commands_), "allocating a command buffer");
}

Recorder::~Recorder() {
    vk.vkDestroyCommandPool(device_, pool_, nullptr);  // frees the command buffer
    vk.vkDestroyDescriptorPool(device_, descriptor_pool_, nullptr);
}

void Recorder::begin() {
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    check(vk.vkBeginCommandBuffer(commands_, &info), "beginning a command buffer");
    vk.vkCmdBindDescriptorSets(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, gpu_.kernels.layout(), 0, 1, &set_, 0, nullptr);
    // The beliefs written by the previous frame's submission are read by this one.
    memory_barrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                   VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_READ_BIT |
                       VK_ACCESS_TRANSFER_WRITE_BIT);
}

void Recorder::dispatch_bytes(Kernel kernel, const void* params, uint32_t bytes, uint32_t alignment, uint32_t x, uint32_t y,
                              uint32_t z) {
    const uint32_t block = gpu_.kernels.push_constant_bytes(kernel);
    if (bytes < block || bytes - block >= std::max(alignment, 4u))
        throw Error("the push constants of " + std::string(kernel_names[static_cast<std::size_t>(kernel)]) + " are " +
                    std::to_string(bytes) + " bytes in C++ (src/vulkan/push_constants.hpp) and " + std::to_string(block) +
                    " in the shader: the two declarations differ");
    vk.vkCmdBindPipeline(commands_, VK_PIPELINE_BIND_POINT_COMPUTE, gpu_.kernels.pipeline(kernel));
    if (block > 0) vk.vkCmdPushConstants(commands_, gpu_.kernels.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, bytes, params);
    vk.vkCmdDispatch(commands_, x, y, z);
}

void Recorder::dispatch_zeroed(Kernel kernel, uint32_t x) {
    const std::array<uint32_t, 32> zeros{};  // 128 bytes: the most a block may have
    dispatch_bytes(kernel, zeros.data(), gpu_.kernels.push_constant_bytes(kernel), 4, x, 1, 1);
}

void Recorder::pass_barrier() {
    memory_barrier(commands_, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void Recorder::end() { check(vk.vkEndCommandBuffer(commands_), "ending a command buffer"); }

void Recorder::submit_and_wait() { gpu_.context.submit_and_wait({commands_}); }

}  // namespace saccade::vulkan
