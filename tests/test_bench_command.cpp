// `saccade bench` end to end on a few frames: it runs, and its JSON holds every row. The figures
// themselves are never asserted (they are the machine's, not the program's).
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "program_fixture.hpp"
#include "test_data.hpp"

namespace {

using namespace saccade::test;

class BenchCommandTest : public ProgramFixture {};

TEST_F(BenchCommandTest, JsonHasEveryRowWithPositiveTimes) {
    const ProgramResult result = run("bench --frames 3 --backend all --input " + quoted(data_file("vtest.avi")) +
                                     " --json " + quoted(temp("bench.json")));
    ASSERT_EQ(result.status, 0) << result.err;
    const json report = json::parse(read_text(temp("bench.json")));
    for (const char* key : {"cpu", "cores", "vulkan_device", "vulkan_driver"}) EXPECT_TRUE(report["machine"].contains(key)) << key;

    std::set<std::string> tasks;
    for (const json& row : report["rows"]) {
        for (const char* key : {"task", "backend", "size", "median_ms", "min_ms", "max_ms", "frames"})
            ASSERT_TRUE(row.contains(key)) << key << " in " << row.dump();
        EXPECT_GT(row["median_ms"].get<double>(), 0) << row.dump();
        EXPECT_EQ(row["frames"], 3) << row.dump();
        EXPECT_EQ(row["size"], "640x480");
        tasks.insert(row["task"].get<std::string>() + "/" + row["backend"].get<std::string>());
    }
    std::vector<std::string> expected{"capture/cpu",
                                      "maps/cpu",
                                      "controller step/cpu",
                                      "search 1 target in FOA/cpu",
                                      "search 1 target in whole image/cpu",
                                      "search 3 targets in FOA/cpu",
                                      "search 3 targets in whole image/cpu",
                                      "opencv spectral residual/opencv",
                                      "opencv fine-grained/opencv",
                                      "opencv BinWang motion/opencv"};
    // lavapipe on the test machines; elsewhere the vulkan rows are skipped with a warning.
    if (report["machine"]["vulkan_device"] != "none")
        expected.insert(expected.end(), {"maps/vulkan", "controller step/vulkan", "pass gabor/vulkan"});
    for (const std::string& task : expected) EXPECT_TRUE(tasks.contains(task)) << task;
}

TEST_F(BenchCommandTest, ScalingAddsARowPerSizeAndPerBatch) {
    const ProgramResult result =
        run("bench --frames 1 --backend cpu --scaling --input " + quoted(data_file("vtest.avi")) + " --json " + quoted(temp("bench.json")));
    ASSERT_EQ(result.status, 0) << result.err;
    const json report = json::parse(read_text(temp("bench.json")));
    std::set<std::string> rows;
    for (const json& row : report["rows"])
        rows.insert(row["task"].get<std::string>() + "/" + row["size"].get<std::string>());
    for (const char* row : {"scaling maps/640x480", "scaling maps/1280x720", "scaling maps/1920x1080", "batch of 1 streams/640x480",
                            "batch of 2 streams/640x480", "batch of 4 streams/640x480", "batch of 8 streams/640x480"})
        EXPECT_TRUE(rows.contains(row)) << row;
}

TEST_F(BenchCommandTest, RefusesASizeTooSmallForThePyramid) {
    expect_failure(run("bench --frames 1 --size 10x10"), "--size 10x10");
}

TEST_F(BenchCommandTest, RefusesASizeThatIsNotWidthByHeight) {
    expect_failure(run("bench --frames 1 --size abc"), "expected WIDTHxHEIGHT");
}

}  // namespace
