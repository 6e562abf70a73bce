// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where the tests find the sample data that scripts/setup copies from Debian's opencv-doc.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace saccade::test {

inline std::filesystem::path data_file(const std::string& name) {
    const char* env = std::getenv("SACCADE_DATA");
    const std::filesystem::path dir = env ? env : SACCADE_DATA_DIR;
    const auto path = dir / name;
    if (!std::filesystem::exists(path))
        ADD_FAILURE() << "sample file " << path << " is missing: run scripts/setup";
    return path;
}

}  // namespace saccade::test
