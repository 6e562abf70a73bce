// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Running the real `saccade` binary in a test: a fresh folder under the system's temporary
// directory per test, the exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace saccade::test {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int failure_status = 2;

inline std::string read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void write_text(const fs::path& file, const std::string& text) { std::ofstream(file, std::ios::binary) << text; }

// For the shell: single quotes (the paths here contain none).
inline std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// One JSON object per line (the program's stdout, timeline.jsonl).
inline std::vector<json> json_lines(const std::string& text) {
    std::vector<json> lines;
    std::istringstream stream(text);
    for (std::string line; std::getline(stream, line);) lines.push_back(json::parse(line));
    return lines;
}

struct ProgramResult {
    int status = -1;
    std::string out;
    std::string err;

    std::vector<json> records() const { return json_lines(out); }
    // The program's own message comes last, after any warnings of the decoders.
    std::string last_error_line() const {
        std::istringstream stream(err);
        std::string last;
        for (std::string line; std::getline(stream, line);)
            if (!line.empty()) last = line;
        return last;
    }
};

inline void expect_failure(const ProgramResult& result, const std::string& message_part) {
    EXPECT_EQ(result.status, failure_status) << result.err;
    const std::string message = result.last_error_line();
    EXPECT_EQ(message.rfind("saccade: ", 0), 0u) << message;
    EXPECT_NE(message.find(message_part), std::string::npos) << "expected '" << message_part << "' in: " << message;
}

class ProgramFixture : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string name = std::string(test->test_suite_name()) + "_" + test->name();
        std::ranges::replace(name, '/', '_');  // parameterised tests
        folder_ = fs::temp_directory_path() / ("saccade_program_" + std::to_string(getpid()) + "_" + name);
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    fs::path temp(const std::string& name) const { return folder_ / name; }
    fs::path out() const { return folder_ / "out"; }

    // environment: assignments for the program alone, "NAME=value ...".
    ProgramResult run(const std::string& arguments, const std::string& environment = "") const {
        const fs::path out_file = temp("stdout.txt");
        const fs::path err_file = temp("stderr.txt");
        const std::string command = environment + " " + quoted(SACCADE_PROGRAM) + " " + arguments + " >" +
                                    quoted(out_file) + " 2>" + quoted(err_file);
        const int status = std::system(command.c_str());
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, read_text(out_file), read_text(err_file)};
    }


private:
    fs::path folder_;
};

}  // namespace saccade::test
