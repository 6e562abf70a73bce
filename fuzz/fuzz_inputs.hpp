// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What each fuzz target does with its bytes, shared with the test suite, which runs the kept
// corpus (fuzz/corpus/<target>/) through the same functions: an input may be refused with
// saccade::Error, anything else (another exception, a crash, a sanitizer report) is a bug.
#include <cstddef>
#include <cstdint>
#include <span>

namespace saccade::fuzz {

using Bytes = std::span<const std::uint8_t>;

void config_input(Bytes bytes);  // the bytes as the YAML of a configuration (parse_config)
void task_input(Bytes bytes);    // the bytes as a task file (parse_task)
// The bytes as a frame for the CPU pipeline: a header of rows, columns, type and row padding,
// then the pixels (repeated to fill the frame); processed twice, the second time as the
// next frame of a sequence.
void frame_input(Bytes bytes);

}  // namespace saccade::fuzz
