// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Which build wrote a result: `saccade --version` and the "saccade" entry of bench JSON and
// summary.json, so that results from two builds can be told apart.
#include <string>

#include <nlohmann/json.hpp>

namespace saccade::cli {

// "saccade 0.1.0 (commit 8c5fed4a1b2c)"
std::string version_text();
// {"version": "0.1.0", "commit": "8c5fed4a1b2c"}
nlohmann::ordered_json build_json();

}  // namespace saccade::cli
