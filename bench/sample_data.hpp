// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The sample data scripts/setup copies: SACCADE_DATA, as for the tests, else the build's folder.
#include <cstdlib>
#include <filesystem>
#include <string>

inline std::filesystem::path sample_file(const std::string& name) {
    const char* env = std::getenv("SACCADE_DATA");
    return std::filesystem::path(env ? env : SACCADE_DATA_DIR) / name;
}
