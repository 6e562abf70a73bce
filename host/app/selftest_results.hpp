// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// `saccade selftest`'s lines: the checks of one case (src/conformance.hpp) gathered per pass.
#include <string>
#include <vector>

#include "conformance.hpp"

namespace saccade::cli {

// A pass's outputs in one case: the worst of them against its tolerance.
struct PassResult {
    std::string pass, worst;  // the pass and its worst output
    double difference = 0, tolerance = 0;
    int outputs = 0;
    bool passed() const { return difference <= tolerance; }  // false for NaN too
};

// One result per pass, in the order the passes first appear. The worst output is the one furthest
// over (or least under) its tolerance; one that fails, NaN included, is worse than any that passes.
std::vector<PassResult> by_pass(const std::vector<PassCheck>& checks);

}  // namespace saccade::cli
