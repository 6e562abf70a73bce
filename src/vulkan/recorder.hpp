// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// One command buffer over one arena, recorded once and submitted as often as needed: the
// descriptor set that binds the arena, the dispatches with their push constants and the
// barriers between passes.
#include <cstdint>

#include "vulkan/arena.hpp"
#include "vulkan/gpu.hpp"

namespace saccade::vulkan {

class Recorder {
public:
    Recorder(const Gpu& gpu, const Arena& arena);
    ~Recorder();
    Recorder(const Recorder&) = delete;
    Recorder& operator=(const Recorder&) = delete;

    // Starts (re)recording; the first barrier orders this submission after the previous one.
    void begin();
    template <class Params>
    void dispatch(Kernel kernel, const Params& params, uint32_t x, uint32_t y = 1, uint32_t z = 1) {
        static_assert(sizeof(Params) <= 128, "push constants are limited to 128 bytes");
        dispatch_bytes(kernel, &params, sizeof(Params), alignof(Params), x, y, z);
    }
    // A dispatch whose push constants are all zero, as many bytes as the kernel's block has.
    void dispatch_zeroed(Kernel kernel, uint32_t x);
    // The kernel's workgroup size (from its SPIR-V): what its group counts divide by.
    const LocalSize& local_size(Kernel kernel) const { return gpu_.kernels.local_size(kernel); }
    // Everything the dispatches so far wrote is visible to the ones that follow.
    void pass_barrier();
    void end();
    void submit_and_wait();

    VkCommandBuffer commands() const { return commands_; }

private:
    // Throws saccade::Error where the struct does not match the shader's push-constant block: it
    // must fill the block and end within its own alignment (C++'s trailing padding) after it.
    void dispatch_bytes(Kernel kernel, const void* params, uint32_t bytes, uint32_t alignment, uint32_t x, uint32_t y, uint32_t z);

    const Gpu& gpu_;
    VkDevice device_;
    VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer commands_ = VK_NULL_HANDLE;
};

// Workgroups of `size` invocations that cover `items`.
inline uint32_t groups(uint32_t items, uint32_t size) { return (items + size - 1) / size; }

}  // namespace saccade::vulkan
