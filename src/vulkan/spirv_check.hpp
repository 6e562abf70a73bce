// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A check of an embedded SPIR-V blob before the driver sees it: a blob that is empty, truncated
// or not SPIR-V would otherwise be undefined behaviour in vkCreateShaderModule (drivers crash
// on it rather than return an error).
#include <cstdint>
#include <span>
#include <string_view>

namespace saccade::vulkan {

// Throws saccade::Error naming `name` unless `code` is a SPIR-V module of at most version 1.3
// (what Vulkan 1.1 takes) whose instructions fill it exactly and that has a GLCompute entry
// point "main".
void check_spirv(std::span<const uint32_t> code, std::string_view name);

// The workgroup size the shader declares (`layout(local_size_x = …) in`, OpExecutionMode
// LocalSize), which the dispatches' group counts divide by: read from the SPIR-V, so that the C++
// side keeps no copy of it. Throws saccade::Error naming `name` where the checked module has none.
struct LocalSize {
    uint32_t x = 1, y = 1, z = 1;
};
LocalSize local_size(std::span<const uint32_t> code, std::string_view name);

// The size in bytes of the shader's push-constant block (the end of its last member), 0 without
// one: what the C++ struct pushed with each dispatch must fill (Recorder::dispatch checks it).
// Throws saccade::Error naming `name` for a block of a type it cannot size.
uint32_t push_constant_bytes(std::span<const uint32_t> code, std::string_view name);

}  // namespace saccade::vulkan
