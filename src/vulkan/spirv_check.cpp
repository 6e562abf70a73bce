// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/spirv_check.hpp"

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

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
// Section 3.32 (instructions), 3.20 (decorations), 3.7 (storage classes).
constexpr uint32_t op_type_int = 21, op_type_float = 22, op_type_vector = 23, op_type_array = 28, op_type_struct = 30,
                   op_type_pointer = 32, op_constant = 43, op_variable = 59, op_decorate = 71, op_member_decorate = 72;
constexpr uint32_t decoration_array_stride = 6, decoration_offset = 35, storage_class_push_constant = 9;
constexpr uint32_t execution_model_gl_compute = 5;

// OpEntryPoint: word count and opcode, execution model, function id, then the name as a
// nul-terminated string packed into words.
bool is_compute_main(std::span<const uint32_t> instruction) {
    if (instruction.size() < 4 || instruction[1] != execution_model_gl_compute) return false;
    const auto* name = reinterpret_cast<const char*>(instruction.data() + 3);
    const std::size_t room = (instruction.size() - 3) * 4;
    return std::strncmp(name, "main", room) == 0 && room > 4;
}

// Calls visit(opcode, instruction) for each instruction of a module that check_spirv accepts
// (every instruction's word count fits the module).
template <class Visit>
void for_each_instruction(std::span<const uint32_t> code, const Visit& visit) {
    for (std::size_t at = header_words; at < code.size(); at += code[at] >> 16)
        visit(code[at] & 0xffff, code.subspan(at, code[at] >> 16));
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
    std::optional<LocalSize> size;
    for_each_instruction(code, [&](uint32_t opcode, std::span<const uint32_t> op) {
        if (opcode == op_execution_mode && op.size() == 6 && op[2] == execution_mode_local_size) size = LocalSize{op[3], op[4], op[5]};
    });
    if (size) return *size;
    throw Error("the embedded shader " + std::string(name) + " declares no literal workgroup size (LocalSize)");
}

uint32_t push_constant_bytes(std::span<const uint32_t> code, std::string_view name) {
    std::map<uint32_t, std::vector<uint32_t>> types;  // id → its OpType… instruction
    std::map<uint32_t, uint32_t> constants, array_strides;
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> member_offsets;  // (struct, member) → offset
    std::optional<uint32_t> push_pointer;  // the type of the PushConstant variable: a pointer to the block
    for_each_instruction(code, [&](uint32_t opcode, std::span<const uint32_t> op) {
        const std::size_t words = op.size();
        if (opcode == op_type_int || opcode == op_type_float || opcode == op_type_vector || opcode == op_type_array ||
            opcode == op_type_struct || opcode == op_type_pointer)
            types[op[1]] = {op.begin(), op.end()};
        else if (opcode == op_constant && words >= 4) constants[op[2]] = op[3];
        else if (opcode == op_decorate && words >= 4 && op[2] == decoration_array_stride) array_strides[op[1]] = op[3];
        else if (opcode == op_member_decorate && words >= 5 && op[3] == decoration_offset) member_offsets[{op[1], op[2]}] = op[4];
        else if (opcode == op_variable && words >= 4 && op[3] == storage_class_push_constant) push_pointer = op[1];
    });
    const auto fail = [&](const std::string& what) -> uint32_t {
        throw Error("the embedded shader " + std::string(name) + "'s push-constant block: " + what);
    };
    if (!push_pointer) return 0;
    const auto pointer = types.find(*push_pointer);
    if (pointer == types.end() || pointer->second.size() < 4) return fail("no pointer type");
    const uint32_t block = pointer->second[3];
    // The bytes a value of a type spans, as laid out by its offsets and strides.
    const auto size_of = [&](const auto& self, uint32_t type) -> uint32_t {
        const auto found = types.find(type);
        if (found == types.end()) return fail("a member of an unknown type");
        const std::vector<uint32_t>& op = found->second;
        switch (op[0] & 0xffff) {
            case op_type_int:
            case op_type_float: return op[2] / 8;
            case op_type_vector: return op[3] * self(self, op[2]);
            case op_type_array: {
                const auto length = constants.find(op[3]);
                const auto stride = array_strides.find(type);
                if (length == constants.end() || stride == array_strides.end()) return fail("an array without a length or stride");
                return length->second == 0 ? 0 : (length->second - 1) * stride->second + self(self, op[2]);
            }
            case op_type_struct: {
                uint32_t end = 0;
                for (uint32_t member = 0; member + 2 < op.size(); ++member) {
                    const auto offset = member_offsets.find({type, member});
                    if (offset == member_offsets.end()) return fail("a member without an offset");
                    end = std::max(end, offset->second + self(self, op[member + 2]));
                }
                return end;
            }
        }
        return fail("a member of a type it cannot size");
    };
    return size_of(size_of, block);
}

}  // namespace saccade::vulkan
