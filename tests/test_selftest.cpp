// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// `saccade selftest`: every pass of both models against the CPU reference on the device, with the
// conformance tests' own checks (src/conformance.hpp); its exit status and its report.
#include <limits>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "program_fixture.hpp"
#include "saccade/devices.hpp"
#include "saccade/version.hpp"
#include "app/selftest_results.hpp"

namespace saccade {
namespace {

using test::json;

class Selftest : public test::ProgramFixture {};

TEST_F(Selftest, ChecksEveryPassOfBothModelsAndPassesOnThisDevice) {
    const test::ProgramResult result = run("selftest --json " + test::quoted(temp("selftest.json")));
    ASSERT_EQ(result.status, 0) << result.out << result.err;
    const json report = json::parse(test::read_text(temp("selftest.json")));
    EXPECT_TRUE(report["passed"]);
    EXPECT_EQ(report["validation_messages"], 0);
    EXPECT_EQ(report["device"]["name"], vulkan_device().name);
    EXPECT_EQ(report["saccade"]["version"], std::string(version()));
    EXPECT_EQ(report["saccade"]["commit"], std::string(git_commit()));

    // One line per pass and case on stdout, each also in the JSON, within its tolerance.
    std::set<std::string> passes, sizes;
    int lines = 0;
    std::istringstream out(result.out);
    for (std::string line; std::getline(out, line);) lines += line.find(" pass  (worst of ") != std::string::npos;
    for (const json& r : report["results"]) {
        EXPECT_TRUE(r["passed"]) << r.dump();
        EXPECT_LE(r["difference"].get<double>(), r["tolerance"].get<double>()) << r.dump();
        EXPECT_GT(r["outputs"].get<int>(), 0) << r.dump();
        passes.insert(r["model"].get<std::string>() + " " + r["pass"].get<std::string>());
        sizes.insert(std::to_string(r["size"][0].get<int>()) + "x" + std::to_string(r["size"][1].get<int>()));
    }
    EXPECT_EQ(lines, static_cast<int>(report["results"].size()));
    const std::set<std::string> every_pass{"itti channels", "itti pyr_down", "itti gabor", "itti center_surround", "itti normalize",
                                           "itti across_scale_sum", "itti saliency", "itti surprise", "goncalves fovea",
                                           "goncalves gaussian_derivatives", "goncalves disparity", "goncalves fovea_saliency"};
    EXPECT_EQ(passes, every_pass);
    EXPECT_TRUE(sizes.contains("641x479") && sizes.contains("333x257")) << "odd sizes";
    EXPECT_NE(result.out.find("selftest: all " + std::to_string(lines) + " passes within tolerance"), std::string::npos) << result.out;
}

// Tolerances a million times tighter than the argued ones: the passes whose backends differ at
// all now fail, and the exit status says so; the exact ones (difference 0) still pass.
TEST_F(Selftest, ExitsWithStatus1WhenAPassIsOutOfTolerance) {
    const test::ProgramResult result = run("selftest --tolerance-scale 1e-6 --json " + test::quoted(temp("selftest.json")));
    ASSERT_EQ(result.status, 1) << result.out << result.err;
    const json report = json::parse(test::read_text(temp("selftest.json")));
    EXPECT_FALSE(report["passed"]);
    EXPECT_EQ(report["tolerance_scale"], 1e-6);
    int failed = 0, exact = 0;
    for (const json& r : report["results"]) {
        failed += !r["passed"].get<bool>();
        exact += r["difference"] == 0.0;
        EXPECT_EQ(r["passed"].get<bool>(), r["difference"].get<double>() <= r["tolerance"].get<double>()) << r.dump();
    }
    EXPECT_GT(failed, 0);
    EXPECT_EQ(failed + exact, static_cast<int>(report["results"].size()));
    EXPECT_NE(result.out.find(" FAIL  (worst of "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("selftest: " + std::to_string(failed) + " of " + std::to_string(report["results"].size()) +
                              " passes out of tolerance"),
              std::string::npos)
        << result.out;
    test::expect_failure(run("selftest --tolerance-scale 0"), "--tolerance-scale");
}

TEST_F(Selftest, ExitsWithStatus2WhenNoVulkanDeviceIsUsable) {
    test::expect_failure(run("selftest", "VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json"), "Vulkan");
    test::expect_failure(run("selftest --device 99"), "--device 99");
}

TEST_F(Selftest, RefusesABackendItCannotCompare) {
    test::expect_failure(run("selftest --backend cpu"), "--backend");
}

// The lines' logic, on checks made up for it: the worst output is the one furthest over its
// tolerance, a NaN fails, a pass's outputs are counted.
TEST(SelftestResults, APassFailsWithItsWorstOutputAndANanFails) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<PassCheck> checks{{"pyr_down", "level 1", 1e-7, 1e-6}, {"pyr_down", "level 2", 3e-6, 1e-6},
                                        {"pyr_down", "level 3", 2e-6, 1e-6}, {"normalize", "map 0", 2e-5, 1e-4},
                                        {"normalize", "map 1", 5e-5, 1e-4},  {"fovea_saliency", "S", nan, 1e-6}};
    const std::vector<cli::PassResult> results = cli::by_pass(checks);
    ASSERT_EQ(results.size(), 3u);
    EXPECT_EQ(results[0].pass, "pyr_down");
    EXPECT_EQ(results[0].outputs, 3);
    EXPECT_EQ(results[0].worst, "level 2");
    EXPECT_FALSE(results[0].passed());
    EXPECT_EQ(results[1].worst, "map 1");
    EXPECT_EQ(results[1].outputs, 2);
    EXPECT_TRUE(results[1].passed());
    EXPECT_FALSE(results[2].passed()) << "NaN";
}

}  // namespace
}  // namespace saccade
