// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/selftest_results.hpp"

#include <algorithm>

namespace saccade::cli {

std::vector<PassResult> by_pass(const std::vector<PassCheck>& checks) {
    std::vector<PassResult> results;
    for (const PassCheck& check : checks) {
        auto result = std::ranges::find(results, check.pass, &PassResult::pass);
        if (result == results.end()) {
            results.push_back({.pass = check.pass, .worst = check.what, .difference = check.difference, .tolerance = check.tolerance});
            result = results.end() - 1;
        }
        ++result->outputs;
        const bool worse = (!check.passed() && result->passed()) ||
                           check.difference / check.tolerance > result->difference / result->tolerance;
        if (worse) {
            result->worst = check.what;
            result->difference = check.difference;
            result->tolerance = check.tolerance;
        }
    }
    return results;
}

}  // namespace saccade::cli
