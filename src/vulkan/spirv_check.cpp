// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/spirv_check.hpp"

#include <cstring>
#include <string>

#include "saccade/error.hpp"

namespace saccade::vulkan {

namespace {

// From the SPIR-V specification, sections 2.3 (physical layout) and 3.
constexpr uint32_t magic = 0x07230203;
constexpr uint32_t max_version = 0x00010300;  // 1.3
constexpr std::size_t header_words = 5;
constexpr uint32_t op_entry_point = 15;
constexpr uint32_t op_execution_mode = 16;
constexpr uint32_t execution_mode_local_size = 17;
constexpr uint32_t execution_model_gl_compute = 5;

// OpEntryPoint: word count and opcode, execution model, function id, then the name as a
// nul-terminated string packed into words.
bool is_compute_main(std::span<const uint32_t> instruction) {
    if (instruction.size() < 4 || instruction[1] != execution_model_gl_compute) return false;
    const auto* name = reinterpret_cast<const char*>(instruction.data() + 3);
    const std::size_t room = (instruction.size() - 3) * 4;
    return std::strncmp(name, "main", room) == 0 && room > 4;
}

}  // namespace

void check_spirv(std::span<const uint32_t> code, std::string_view name) {
    const auto fail = [&](const std::string& what) {
        throw Error("the embedded shader " + std::string(name) + " is corrupt: " + what + " (rebuild saccade)");
    };
    if (code.size() < header_words) fail("it has " + std::to_string(code.size()) + " words, less than a SPIR-V header");
    if (code[0] != magic) fail("no SPIR-V magic number");
    if (code[1] > max_version) fail("SPIR-V version " + std::to_string(code[1] >> 16) + "." + std::to_string((code[1] >> 8) & 0xff) + " is newer than 1.3");
    if (code[3] == 0) fail("its id bound is 0");
    bool entry_point = false;
    for (std::size_t at = header_words; at < code.size();) {
        const uint32_t words = code[at] >> 16, opcode = code[at] & 0xffff;
        if (words == 0 || at + words > code.size())
            fail("the instruction at word " + std::to_string(at) + " runs past the end (truncated)");
        if (opcode == op_entry_point) entry_point = entry_point || is_compute_main(code.subspan(at, words));
        at += words;
    }
    if (!entry_point) fail("no compute entry point \"main\"");
}

LocalSize local_size(std::span<const uint32_t> code, std::string_view name) {
    // OpExecutionMode: word count and opcode, the entry point, the mode, then x, y, z for LocalSize.
    for (std::size_t at = header_words; at < code.size(); at += code[at] >> 16) {
        const uint32_t words = code[at] >> 16, opcode = code[at] & 0xffff;
        if (opcode == op_execution_mode && words == 6 && code[at + 2] == execution_mode_local_size)
            return {code[at + 3], code[at + 4], code[at + 5]};
    }
    throw Error("the embedded shader " + std::string(name) + " declares no literal workgroup size (LocalSize)");
}

}  // namespace saccade::vulkan
