// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/arena.hpp"

#include <atomic>
#include <cstdlib>
#include <optional>
#include <string_view>

#include <opencv2/imgproc.hpp>

#include "saccade/devices.hpp"
#include "saccade/error.hpp"
#include "vulkan/fault_injection.hpp"

namespace saccade::vulkan {

namespace {

// The device memory every arena holds now, for the soak's leak check.
std::atomic<std::uint64_t> bytes_in_use{0};

constexpr VkMemoryPropertyFlags host_flags = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;

std::optional<uint32_t> find_memory_type(const VkPhysicalDeviceMemoryProperties& memory, uint32_t allowed,
                                         VkMemoryPropertyFlags flags) {
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i)
        if ((allowed & (1u << i)) && (memory.memoryTypes[i].propertyFlags & flags) == flags) return i;
    return std::nullopt;
}

// SACCADE_VK_STAGING=1 takes the staged path even on unified memory, so that the path of discrete
// GPUs is tested on lavapipe too.
bool staging_forced() {
    const char* value = std::getenv("SACCADE_VK_STAGING");
    return value && std::string_view(value) == "1";
}

// Unified memory: every device-local type can be mapped, so a staging copy would only copy.
bool unified_memory(const VkPhysicalDeviceMemoryProperties& memory) {
    for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
        const VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
        if ((flags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT) && (flags & host_flags) != host_flags) return false;
    }
    return true;
}

struct BufferMemory {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize bytes = 0;  // of memory
};

void destroy_buffer(VkDevice device, VkBuffer buffer, VkDeviceMemory memory, VkDeviceSize bytes) {
    vk.vkDestroyBuffer(device, buffer, nullptr);
    vk.vkFreeMemory(device, memory, nullptr);  // unmaps
    bytes_in_use -= bytes;
}

BufferMemory create_buffer(const Context& context, VkDeviceSize bytes, VkBufferUsageFlags usage,
                           VkMemoryPropertyFlags preferred, VkMemoryPropertyFlags required) {
    BufferMemory result;
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = bytes;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    check(vk.vkCreateBuffer(context.device(), &info, nullptr, &result.buffer), "creating a buffer");
    VkMemoryRequirements requirements;
    vk.vkGetBufferMemoryRequirements(context.device(), result.buffer, &requirements);
    auto type = find_memory_type(context.memory(), requirements.memoryTypeBits, preferred | required);
    if (!type) type = find_memory_type(context.memory(), requirements.memoryTypeBits, required);
    VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    allocate.allocationSize = requirements.size;
    allocate.memoryTypeIndex = type.value_or(0);
    VkResult status = type ? injected_fault(FaultSite::allocate) : VK_ERROR_FEATURE_NOT_PRESENT;
    if (status == VK_SUCCESS) status = vk.vkAllocateMemory(context.device(), &allocate, nullptr, &result.memory);
    if (status == VK_SUCCESS) status = vk.vkBindBufferMemory(context.device(), result.buffer, result.memory, 0);
    if (status != VK_SUCCESS) {
        if (result.memory) vk.vkFreeMemory(context.device(), result.memory, nullptr);
        vk.vkDestroyBuffer(context.device(), result.buffer, nullptr);
        check(status, "allocating " + std::to_string(bytes) + " bytes of device memory");
    }
    result.bytes = requirements.size;
    bytes_in_use += result.bytes;
    return result;
}

uint32_t* map(const Context& context, VkDeviceMemory memory) {
    void* data = nullptr;
    check(vk.vkMapMemory(context.device(), memory, 0, VK_WHOLE_SIZE, 0, &data), "mapping memory");
    return static_cast<uint32_t*>(data);
}

}  // namespace

void memory_barrier(VkCommandBuffer commands, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access) {
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = src_access;
    barrier.dstAccessMask = dst_access;
    vk.vkCmdPipelineBarrier(commands, src_stage, dst_stage, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

// Whole vec4s, for the view of four words at a time (a size past the last whole vec4 that 32 bits
// hold would wrap: it is refused with the sizes no device allows).
Arena::Arena(const Context& context, uint32_t words)
    : device_(context.device()), words_(words <= UINT32_MAX - 3 ? (words + 3) / 4 * 4 : UINT32_MAX) {
    const VkDeviceSize bytes = VkDeviceSize{words_} * 4;
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    if (bytes > limits.maxStorageBufferRange)
        throw Error("the frame needs a storage buffer of " + std::to_string(bytes) + " bytes; the Vulkan device " +
                    context.properties().deviceName + " allows " + std::to_string(limits.maxStorageBufferRange));
    if (words_ > limits.maxTexelBufferElements)
        throw Error("the frame needs a texel buffer of " + std::to_string(words_) + " words; the Vulkan device " +
                    context.properties().deviceName + " allows " + std::to_string(limits.maxTexelBufferElements));
    const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT |
                                     VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    const bool unified = unified_memory(context.memory()) && !staging_forced();
    const BufferMemory arena = unified ? create_buffer(context, bytes, usage, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, host_flags)
                                       : create_buffer(context, bytes, usage, 0, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    buffer_ = arena.buffer;
    memory_ = arena.memory;
    bytes_ = arena.bytes;
    try {  // a constructor that throws runs no destructor: release() frees what was made
        if (unified) {
            host_ = map(context, memory_);
        } else {
            const BufferMemory staging = create_buffer(
                context, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                VK_MEMORY_PROPERTY_HOST_CACHED_BIT, host_flags);
            staging_ = staging.buffer;
            staging_memory_ = staging.memory;
            staging_bytes_ = staging.bytes;
            host_ = map(context, staging_memory_);
        }
        words_view_ = create_view(VK_FORMAT_R32_UINT);
        quads_view_ = create_view(VK_FORMAT_R32G32B32A32_UINT);
    } catch (...) {
        release();
        throw;
    }
}

Arena::~Arena() { release(); }

VkBufferView Arena::create_view(VkFormat format) const {
    VkBufferViewCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_VIEW_CREATE_INFO};
    info.buffer = buffer_;
    info.format = format;
    info.range = VK_WHOLE_SIZE;
    VkBufferView view = VK_NULL_HANDLE;
    check(vk.vkCreateBufferView(device_, &info, nullptr, &view), "creating a texel-buffer view of the arena");
    return view;
}

void Arena::release() {
    for (VkBufferView view : {words_view_, quads_view_})
        if (view) vk.vkDestroyBufferView(device_, view, nullptr);
    destroy_buffer(device_, buffer_, memory_, bytes_);
    if (staging_) destroy_buffer(device_, staging_, staging_memory_, staging_bytes_);
}

void Arena::write_bgrx8(uint32_t offset, const cv::Mat& bgr) const {
    // The arena's words, which cvtColor writes as long as the type it makes is CV_8UC4.
    if (bgr.type() != CV_8UC3) throw Error("internal: the Vulkan frame upload takes BGR8 images only");
    cv::Mat frame(bgr.size(), CV_8UC4, host_ + offset);
    cv::cvtColor(bgr, frame, cv::COLOR_BGR2BGRA);
}

void Arena::record_upload(VkCommandBuffer commands, uint32_t begin, uint32_t end) const {
    if (!staged() || begin == end) return;
    const VkBufferCopy region{VkDeviceSize{begin} * 4, VkDeviceSize{begin} * 4, VkDeviceSize{end - begin} * 4};
    vk.vkCmdCopyBuffer(commands, staging_, buffer_, 1, &region);
    memory_barrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                   VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

void Arena::record_download(VkCommandBuffer commands, uint32_t begin, uint32_t end) const {
    if (!staged()) {
        memory_barrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                       VK_PIPELINE_STAGE_HOST_BIT, VK_ACCESS_HOST_READ_BIT);
        return;
    }
    memory_barrier(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                   VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
    if (begin != end) {
        const VkBufferCopy region{VkDeviceSize{begin} * 4, VkDeviceSize{begin} * 4, VkDeviceSize{end - begin} * 4};
        vk.vkCmdCopyBuffer(commands, buffer_, staging_, 1, &region);
    }
    memory_barrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                   VK_ACCESS_HOST_READ_BIT);
}

}  // namespace saccade::vulkan

namespace saccade::vulkan {

std::uint64_t memory_in_use() { return bytes_in_use.load(); }

}  // namespace saccade::vulkan
