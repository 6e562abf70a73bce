// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: fuzz_inputs.hpp's frame_input; saccade::Error is a refusal, not a finding.
#include "fuzz_inputs.hpp"
#include "saccade/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        saccade::fuzz::frame_input({data, size});
    } catch (const saccade::Error&) {
    }
    return 0;
}
