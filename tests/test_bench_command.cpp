// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// `saccade bench` end to end on a few frames: it runs, and its JSON holds every row. The figures
// themselves are never asserted (they are the machine's, not the program's).
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "program_fixture.hpp"
#include "saccade/version.hpp"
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
    EXPECT_EQ(report["saccade"]["version"], std::string(saccade::version()));
    EXPECT_EQ(report["saccade"]["commit"], std::string(saccade::git_commit()));

    std::set<std::string> tasks;
    std::set<std::string> with_device_memory;
    for (const json& row : report["rows"]) {
        for (const char* key : {"task", "backend", "size", "median_ms", "min_ms", "max_ms", "frames"})
            ASSERT_TRUE(row.contains(key)) << key << " in " << row.dump();
        EXPECT_GT(row["median_ms"].get<double>(), 0) << row.dump();
        EXPECT_EQ(row["frames"], 3) << row.dump();
        EXPECT_EQ(row["size"], "640x480");
        // The FOA searches find what the whole image's found (issue 16): on these frames, all of it.
        const bool in_foa = row["task"].get<std::string>().ends_with("in FOA");
        EXPECT_EQ(row.contains("found_where_whole_found"), in_foa) << row.dump();
        if (in_foa) EXPECT_GE(row["found_where_whole_found"].get<double>(), 0.95) << row.dump();
        tasks.insert(row["task"].get<std::string>() + "/" + row["backend"].get<std::string>());
        if (row.contains("device_mib")) with_device_memory.insert(row["task"].get<std::string>() + "/" + row["backend"].get<std::string>());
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
    const bool vulkan = report["machine"]["vulkan_device"] != "none";
    std::vector<std::string> backends{"cpu"};
    if (vulkan) {
        expected.insert(expected.end(), {"maps/vulkan", "controller step/vulkan"});
        backends.push_back("vulkan");
    }
    for (const std::string& backend : backends)  // the slowest pass visible on each backend
        for (const char* pass : {"channels", "pyr_down", "gabor", "center_surround", "normalize", "across_scale_sum",
                                 "saliency", "surprise"})
            expected.push_back(std::string("pass ") + pass + "/" + backend);
    for (const std::string& task : expected) EXPECT_TRUE(tasks.contains(task)) << task;
    EXPECT_EQ(with_device_memory, vulkan ? std::set<std::string>{"maps/vulkan"} : std::set<std::string>{});

    // One 1920x1080 stream per backend through the pipeline and the controller, warm-up included.
    ASSERT_EQ(report["memory"].size(), backends.size()) << report["memory"].dump();
    for (std::size_t i = 0; i < backends.size(); ++i) {
        const json& memory = report["memory"][i];
        EXPECT_EQ(memory["backend"], backends[i]);
        EXPECT_EQ(memory["size"], "1920x1080");
        EXPECT_EQ(memory["frames"], 6);
        for (const char* key : {"rss_mib", "peak_rss_mib", "stream_rss_mib", "device_mib"})
            ASSERT_TRUE(memory.contains(key)) << key << " in " << memory.dump();
        EXPECT_GT(memory["rss_mib"].get<double>(), 0);
        EXPECT_GE(memory["peak_rss_mib"].get<double>(), memory["rss_mib"].get<double>());
        EXPECT_EQ(memory["device_mib"].get<double>() > 0, backends[i] == "vulkan") << memory.dump();
    }
    for (const char* heading : {"device_MiB", "peak_MiB", "stream through pipeline and controller"})
        EXPECT_NE(result.out.find(heading), std::string::npos) << heading << " in the table:\n" << result.out;
}

TEST_F(BenchCommandTest, ScalingAddsARowPerSizeAndPerBatchAndAPlot) {
    const ProgramResult result = run("bench --frames 1 --backend cpu --scaling --input " + quoted(data_file("vtest.avi")) +
                                     " --json " + quoted(temp("bench.json")) + " --plot " + quoted(temp("scaling.png")));
    ASSERT_EQ(result.status, 0) << result.err;
    const json report = json::parse(read_text(temp("bench.json")));
    std::map<std::string, std::string> notes;
    for (const json& row : report["rows"])
        notes[row["task"].get<std::string>() + "/" + row["size"].get<std::string>()] = row.value("note", "");
    for (const char* row : {"scaling maps/320x240", "scaling maps/640x480", "scaling maps/1280x720", "scaling maps/1920x1080",
                            "batch of 1 streams/640x480", "batch of 2 streams/640x480", "batch of 4 streams/640x480",
                            "batch of 8 streams/640x480"})
        EXPECT_TRUE(notes.contains(row)) << row;
    // 320x240 is below the default pyramid's 256 pixels: it runs one octave shorter, and says so.
    EXPECT_EQ(notes["scaling maps/320x240"], "8 levels: c 1-3, maps at level 3");
    EXPECT_EQ(notes["scaling maps/640x480"], "");
    const cv::Mat plot = cv::imread(temp("scaling.png").string());
    EXPECT_EQ(plot.size(), cv::Size(1200, 460));
}

TEST_F(BenchCommandTest, RefusesAPlotWithoutScaling) {
    expect_failure(run("bench --frames 1 --plot " + quoted(temp("scaling.png"))), "--scaling");
}

TEST_F(BenchCommandTest, RefusesNoFrames) { expect_failure(run("bench --frames 0"), "--frames"); }

TEST_F(BenchCommandTest, RefusesAnEmptySize) { expect_failure(run("bench --frames 1 --size 0x0"), "--size 0x0"); }

TEST_F(BenchCommandTest, RefusesAMissingInput) {
    expect_failure(run("bench --frames 1 --input " + quoted(temp("missing.avi"))), "missing.avi");
}

TEST_F(BenchCommandTest, RefusesASizeTooSmallForThePyramid) {
    expect_failure(run("bench --frames 1 --size 10x10"), "--size 10x10");
}

TEST_F(BenchCommandTest, RefusesASizeThatIsNotWidthByHeight) {
    expect_failure(run("bench --frames 1 --size abc"), "expected WIDTHxHEIGHT");
}

}  // namespace
