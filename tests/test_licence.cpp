// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The licence: LICENSE is the Apache License 2.0, and every source file says so in an SPDX line
// near its top, so that a file copied out of the tree still carries its licence.
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace saccade {
namespace {

namespace fs = std::filesystem;

std::string head_of(const fs::path& file, std::size_t lines) {
    std::ifstream in(file);
    std::string text, line;
    for (std::size_t i = 0; i < lines && std::getline(in, line); ++i) text += line + '\n';
    return text;
}

TEST(Licence, LicenseFileIsApache2) {
    const std::string text = head_of(fs::path(SACCADE_SOURCE_DIR) / "LICENSE", 5);
    EXPECT_NE(text.find("Apache License"), std::string::npos);
    EXPECT_NE(text.find("Version 2.0, January 2004"), std::string::npos);
}

TEST(Licence, EverySourceFileCarriesAnSpdxLine) {
    const fs::path root(SACCADE_SOURCE_DIR);
    const std::set<std::string> extensions{".cpp", ".hpp", ".h", ".comp", ".glsl", ".cmake", ".in", ".py", ".pyi"};
    int checked = 0;
    for (const char* folder : {"src", "include", "host", "tests", "bench", "fuzz", "shaders", "examples", "cmake", "scripts", "python"})
        for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root / folder)) {
            const fs::path& file = entry.path();
            const bool source = entry.is_regular_file() && (extensions.contains(file.extension().string()) ||
                                                            file.filename() == "CMakeLists.txt" || folder == std::string("scripts"));
            if (!source) continue;
            ++checked;
            EXPECT_NE(head_of(file, 4).find("SPDX-License-Identifier: Apache-2.0"), std::string::npos) << file;
        }
    EXPECT_GT(checked, 200) << "the source folders were found";
}

}  // namespace
}  // namespace saccade
