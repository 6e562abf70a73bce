// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The fuzz targets' kept corpus (fuzz/corpus/<target>/, grown by scripts/fuzz) and the inputs
// that once found a bug (fuzz/regressions/<target>/), run through the same functions as the
// targets: each input is accepted or refused with saccade::Error, nothing else.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz_inputs.hpp"
#include "saccade/error.hpp"

namespace saccade {
namespace {

namespace fs = std::filesystem;

struct Target {
    const char* name;
    std::function<void(fuzz::Bytes)> input;
};

class FuzzCorpus : public ::testing::TestWithParam<Target> {};

TEST_P(FuzzCorpus, EveryKeptInputIsAcceptedOrRefusedWithAnError) {
    const fs::path root = fs::path(SACCADE_SOURCE_DIR) / "fuzz";
    long inputs = 0, refused = 0;
    for (const char* kind : {"corpus", "regressions"}) {
        const fs::path folder = root / kind / GetParam().name;
        if (!fs::is_directory(folder)) continue;
        for (const auto& entry : fs::directory_iterator(folder)) {
            std::ifstream file(entry.path(), std::ios::binary);
            const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(file), {}};
            ++inputs;
            try {
                GetParam().input(bytes);
            } catch (const Error&) {
                ++refused;
            } catch (const std::exception& e) {
                ADD_FAILURE() << entry.path() << ": " << e.what();
            }
        }
    }
    EXPECT_GE(inputs, 3) << "the corpus of " << GetParam().name << " is missing";
    EXPECT_GT(refused, 0) << "no input of the corpus is invalid: the seeds cover only the good path";
    EXPECT_LT(refused, inputs) << "no input of the corpus is valid: the seeds cover only errors";
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzCorpus,
                         ::testing::Values(Target{"config", fuzz::config_input}, Target{"task", fuzz::task_input},
                                           Target{"frame", fuzz::frame_input}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace saccade
