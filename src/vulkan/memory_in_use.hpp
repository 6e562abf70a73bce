// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// For the fault and soak tests: what the arenas hold (src/vulkan/arena.cpp counts it).
#include <cstdint>

namespace saccade::vulkan {

// Bytes of device memory that saccade's Vulkan pipelines hold now, all devices together (the
// frame buffers; 0 on the CPU backend). Constant while the frame size stays: a long run that
// grows it leaks. A user's own figure is Pipeline::device_memory_bytes().
std::uint64_t memory_in_use();

}  // namespace saccade::vulkan
