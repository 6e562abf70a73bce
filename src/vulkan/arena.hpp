// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The one storage buffer that holds every plane of a frame (see frame_layout.hpp), allocated once
// per frame size. Device-local memory; where that memory is also host-visible (lavapipe,
// integrated GPUs: unified memory) the host reads and writes it directly, else a host-visible
// staging mirror carries the upload and the downloads (SACCADE_VK_STAGING=1 forces the mirror).
// The shaders write the arena as a storage buffer and read it through a texel-buffer view of the
// same memory (shaders/common.glsl says why).
#include <cstdint>

#include <opencv2/core.hpp>

#include "vulkan/context.hpp"

namespace saccade::vulkan {

class Arena {
public:
    Arena(const Context& context, uint32_t words);
    ~Arena();
    Arena(const Arena&) = delete;
    Arena& operator=(const Arena&) = delete;

    VkBuffer buffer() const { return buffer_; }
    // The whole arena as uniform texel buffers: of 32-bit words (R32_UINT) and of four words at a
    // time (R32G32B32A32_UINT; texel i holds words 4i … 4i + 3).
    VkBufferView words_view() const { return words_view_; }
    VkBufferView quads_view() const { return quads_view_; }
    uint32_t words() const { return words_; }
    // What the host reads and writes: the arena itself or its staging mirror.
    uint32_t* host() const { return host_; }
    float* host_float(uint32_t offset) const { return reinterpret_cast<float*>(host_ + offset); }
    // An 8-bit BGR frame from word `offset` on, as the shaders read it (shaders/frame.glsl): a
    // word per pixel, B, G, R and a fourth byte, rows packed without padding.
    void write_bgrx8(uint32_t offset, const cv::Mat& bgr) const;
    bool staged() const { return staging_ != VK_NULL_HANDLE; }
    // Copies words [begin, end) between the mirror and the arena, with the barriers that order
    // them against the host and the compute passes; nothing without staging.
    void record_upload(VkCommandBuffer commands, uint32_t begin, uint32_t end) const;
    void record_download(VkCommandBuffer commands, uint32_t begin, uint32_t end) const;

private:
    VkBufferView create_view(VkFormat format) const;
    void release();  // everything made so far, also when the constructor fails part-way

    VkDevice device_;
    uint32_t words_;
    VkBuffer buffer_ = VK_NULL_HANDLE, staging_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE, staging_memory_ = VK_NULL_HANDLE;
    VkBufferView words_view_ = VK_NULL_HANDLE, quads_view_ = VK_NULL_HANDLE;
    VkDeviceSize bytes_ = 0, staging_bytes_ = 0;  // of memory_, staging_memory_
    uint32_t* host_ = nullptr;
};

// A global memory barrier from the stages and accesses `src` to `dst`.
void memory_barrier(VkCommandBuffer commands, VkPipelineStageFlags src_stage, VkAccessFlags src_access,
                    VkPipelineStageFlags dst_stage, VkAccessFlags dst_access);

}  // namespace saccade::vulkan
