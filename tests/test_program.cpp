// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The `saccade` program end to end: the real binary on the sample data and on broken inputs,
// each test in a fresh folder under the system's temporary directory.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "program_fixture.hpp"
#include "saccade/version.hpp"
#include "program_video.hpp"
#include "test_data.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace saccade::test;

constexpr int map_level = 4;  // the default configuration's

constexpr float largest = std::numeric_limits<float>::max();

// A float map at the map level whose values are finite and within [low, high]; the spec bounds
// only S (to [0, ceiling]), so by default only finiteness is checked.
void expect_map(const fs::path& file, cv::Size input_size, float low = -largest, float high = largest) {
    SCOPED_TRACE(file.string());
    const cv::Mat map = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(map.empty());
    EXPECT_EQ(map.type(), CV_32F);
    // The map level's pixels inside the frame: ⌈side / 2^map_level⌉.
    EXPECT_EQ(map.size(), cv::Size(((input_size.width - 1) >> map_level) + 1, ((input_size.height - 1) >> map_level) + 1));
    cv::Point bad;
    // checkRange excludes its maximum.
    EXPECT_TRUE(cv::checkRange(map, true, &bad, low, std::nextafter(high, largest)))
        << "value " << map.at<float>(bad) << " at " << bad;
}

void expect_record(const json& record, const fs::path& input, long frame, cv::Size input_size) {
    for (const char* key :
         {"input", "frame", "width", "height", "map_width", "map_height", "fixations", "surprise_peak"})
        EXPECT_TRUE(record.contains(key)) << key;
    EXPECT_EQ(record["input"], input.string());
    EXPECT_EQ(record["frame"], frame);
    EXPECT_EQ(record["width"], input_size.width);
    EXPECT_EQ(record["height"], input_size.height);
    EXPECT_EQ(record["map_width"], ((input_size.width - 1) >> map_level) + 1);
    EXPECT_EQ(record["map_height"], ((input_size.height - 1) >> map_level) + 1);
    ASSERT_TRUE(record["fixations"].is_array());
    EXPECT_FALSE(record["fixations"].empty());
    for (const json& fixation : record["fixations"]) {
        expect_inside(fixation, input_size);
        EXPECT_GE(fixation["value"], 0.0);
    }
}

class ProgramTest : public saccade::test::ProgramFixture {
protected:
    ProgramResult saliency(std::initializer_list<fs::path> inputs, const std::string& options = "") const {
        std::string arguments = "saliency";
        for (const fs::path& input : inputs) arguments += " " + quoted(input);
        return run(arguments + " --out " + quoted(out()) + " " + options);
    }
};

class ProgramImageTest : public ProgramTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ProgramImageTest, WritesFloatMapsHeatmapAndOneRecord) {
    const fs::path input = saccade::test::data_file(GetParam());
    const cv::Size size = cv::imread(input.string()).size();
    const ProgramResult result = saliency({input});
    ASSERT_EQ(result.status, 0) << result.err;

    const fs::path folder = out() / input.stem();
    expect_map(folder / "saliency.tiff", size, 0.0f, 1.0f);
    for (const char* feature : {"intensity", "color", "orientation"})
        expect_map(folder / ("conspicuity_" + std::string(feature) + ".tiff"), size);
    const cv::Mat heatmap = cv::imread((folder / "heatmap.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(heatmap.size(), size);
    EXPECT_EQ(heatmap.type(), CV_8UC3);

    const std::vector<json> records = result.records();
    ASSERT_EQ(records.size(), 1u);
    expect_record(records[0], input, 0, size);
    EXPECT_LE(records[0]["fixations"].size(), 5u);
    EXPECT_TRUE(records[0]["surprise_peak"].is_null());
}

INSTANTIATE_TEST_SUITE_P(SampleImages, ProgramImageTest, ::testing::Values("fruits.jpg", "smarties.png"));

TEST_F(ProgramTest, FixationsOptionSetsTheCount) {
    const ProgramResult result = saliency({saccade::test::data_file("fruits.jpg")}, "--fixations 2");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.records().at(0)["fixations"].size(), 2u);
}

TEST_F(ProgramTest, VideoWritesEveryFrameAndItsSurprisePeak) {
    const fs::path video = temp("short.avi");
    const int frames = 12;
    const cv::Size size = write_test_video(video, frames);
    const ProgramResult result = saliency({video});
    ASSERT_EQ(result.status, 0) << result.err;

    const std::vector<json> records = result.records();
    ASSERT_EQ(records.size(), static_cast<std::size_t>(frames));
    for (int frame = 0; frame < frames; ++frame) {
        SCOPED_TRACE(frame);
        expect_map(frame_file(out() / "short", frame, "saliency"), size, 0.0f, 1.0f);
        expect_map(frame_file(out() / "short", frame, "surprise"), size);
        const json& record = records[frame];
        expect_record(record, video, frame, size);
        if (frame == 0) {
            EXPECT_TRUE(record["surprise_peak"].is_null());
            continue;
        }
        ASSERT_TRUE(record["surprise_peak"].is_object());
        EXPECT_GE(record["surprise_peak"]["bits"], 0.0);
        expect_inside(record["surprise_peak"], size);
    }
}

TEST_F(ProgramTest, EveryWritesEveryNthFrameButPrintsAll) {
    const fs::path video = temp("short.avi");
    write_test_video(video, 5);
    const ProgramResult result = saliency({video}, "--every 2");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.records().size(), 5u);
    for (int frame = 0; frame < 5; ++frame) {
        EXPECT_EQ(fs::exists(frame_file(out() / "short", frame, "saliency")), frame % 2 == 0) << frame;
        EXPECT_EQ(fs::exists(frame_file(out() / "short", frame, "surprise")), frame % 2 == 0) << frame;
    }
}

TEST_F(ProgramTest, AcceptsGrey16BitAndFourChannelPng) {
    const cv::Mat colour = cv::imread(saccade::test::data_file("fruits.jpg").string());
    cv::Mat grey, deep, bgra;
    cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
    colour.convertTo(deep, CV_16U, 257.0);
    cv::cvtColor(colour, bgra, cv::COLOR_BGR2BGRA);
    ASSERT_TRUE(cv::imwrite(temp("grey.png").string(), grey));
    ASSERT_TRUE(cv::imwrite(temp("deep.png").string(), deep));
    ASSERT_TRUE(cv::imwrite(temp("bgra.png").string(), bgra));
    ASSERT_EQ(cv::imread(temp("deep.png").string(), cv::IMREAD_UNCHANGED).depth(), CV_16U);

    const ProgramResult result = saliency({temp("grey.png"), temp("deep.png"), temp("bgra.png")});
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.records().size(), 3u);
}

TEST_F(ProgramTest, RefusesAMissingFile) { expect_failure(saliency({temp("missing.jpg")}), "no such file"); }

TEST_F(ProgramTest, RefusesATextFileNamedPng) {
    write_text(temp("x.png"), "this is not an image\n");
    expect_failure(saliency({temp("x.png")}), "not an image");
}

TEST_F(ProgramTest, RefusesAnEmptyFile) {
    write_text(temp("empty.jpg"), "");
    expect_failure(saliency({temp("empty.jpg")}), "empty");
}

TEST_F(ProgramTest, RefusesAnImageSmallerThanThePyramid) {
    ASSERT_TRUE(cv::imwrite(temp("small.png").string(), cv::Mat(50, 100, CV_8UC3, cv::Scalar(10, 200, 30))));
    expect_failure(saliency({temp("small.png")}), "64 pixels a side");
}

TEST_F(ProgramTest, RefusesATruncatedJpeg) {
    const std::string jpeg = read_text(saccade::test::data_file("fruits.jpg"));
    write_text(temp("half.jpg"), jpeg.substr(0, jpeg.size() / 2));
    expect_failure(saliency({temp("half.jpg")}), "truncated");
}

TEST_F(ProgramTest, RefusesAConfigurationValueOutOfRange) {
    write_text(temp("attention.yaml"), "surprise:\n  xi: 2\n");
    const ProgramResult result =
        saliency({saccade::test::data_file("fruits.jpg")}, "--config " + quoted(temp("attention.yaml")));
    expect_failure(result, "surprise.xi");
}

TEST_F(ProgramTest, RefusesAnUnknownBackend) {
    expect_failure(saliency({saccade::test::data_file("fruits.jpg")}, "--backend abacus"), "abacus");
}

TEST_F(ProgramTest, VulkanBackendWritesTheSameRecordAsTheCpu) {
    const fs::path input = saccade::test::data_file("fruits.jpg");
    const ProgramResult cpu = saliency({input}, "--backend cpu");
    const ProgramResult gpu = saliency({input}, "--backend vulkan --device 0");
    ASSERT_EQ(gpu.status, 0) << gpu.err;
    ASSERT_EQ(cpu.records().size(), 1u);
    ASSERT_EQ(gpu.records().size(), 1u);
    EXPECT_EQ(cpu.records()[0]["fixations"].size(), gpu.records()[0]["fixations"].size());
    EXPECT_EQ(cpu.records()[0]["fixations"][0]["x"], gpu.records()[0]["fixations"][0]["x"]);
    EXPECT_EQ(cpu.records()[0]["fixations"][0]["y"], gpu.records()[0]["fixations"][0]["y"]);
}

TEST_F(ProgramTest, RefusesAVulkanDeviceThatDoesNotExist) {
    expect_failure(saliency({saccade::test::data_file("fruits.jpg")}, "--backend vulkan --device 99"), "--device 99");
}

TEST_F(ProgramTest, ListsTheVulkanDevices) {
    const ProgramResult result = run("devices");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("0*"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("compute queue: yes"), std::string::npos) << result.out;
}

// camera:N is read as `saccade run` reads it; no test machine has a camera, so this checks that
// the input goes to the camera (and its errors name it), not that frames come.
TEST_F(ProgramTest, TakesACameraAsInputAndNamesOneThatCannotBeOpened) {
    const ProgramResult unopened = run("saliency camera:97 --out " + quoted(out()));
    expect_failure(unopened, "");
    EXPECT_EQ(unopened.last_error_line(), "saccade: camera:97: camera 97 cannot be opened");
    const ProgramResult malformed = run("saliency camera:x --out " + quoted(out()));
    expect_failure(malformed, "");
    EXPECT_EQ(malformed.last_error_line(), "saccade: camera:x: a camera is camera:N with N a device number (0, 1, ...)");
}

TEST_F(ProgramTest, RefusesAnOutputFolderThatCannotBeCreated) {
    const ProgramResult result =
        run("saliency " + quoted(saccade::test::data_file("fruits.jpg")) + " --out /proc/forbidden");
    expect_failure(result, "/proc/forbidden");
}

TEST_F(ProgramTest, ReportsATruncatedVideoAfterWritingTheFramesBeforeTheBreak) {
    const fs::path video = temp("cut.avi");
    write_test_video(video, 20);
    fs::resize_file(video, fs::file_size(video) * 6 / 10);
    const ProgramResult result = saliency({video});
    expect_failure(result, "frames");

    const std::vector<json> records = result.records();
    ASSERT_FALSE(records.empty());
    EXPECT_LT(records.size(), 20u);
    for (std::size_t frame = 0; frame < records.size(); ++frame) {
        EXPECT_EQ(records[frame]["frame"], frame);
        EXPECT_TRUE(fs::exists(frame_file(out() / "cut", static_cast<int>(frame), "saliency"))) << frame;
        EXPECT_TRUE(fs::exists(frame_file(out() / "cut", static_cast<int>(frame), "surprise"))) << frame;
    }
}

TEST_F(ProgramTest, ReportsABadInputAmongSeveralAndWritesTheOthers) {
    const fs::path good = saccade::test::data_file("fruits.jpg");
    const ProgramResult result = saliency({good, temp("missing.png"), saccade::test::data_file("smarties.png")});
    expect_failure(result, "1 of 3 inputs failed");
    EXPECT_NE(result.err.find("missing.png: no such file"), std::string::npos) << result.err;
    EXPECT_EQ(result.records().size(), 2u);
    EXPECT_TRUE(fs::exists(out() / "fruits" / "saliency.tiff"));
    EXPECT_TRUE(fs::exists(out() / "smarties" / "saliency.tiff"));
}

TEST_F(ProgramTest, RefusesAnUnknownOption) {
    const ProgramResult result = saliency({saccade::test::data_file("fruits.jpg")}, "--bogus");
    EXPECT_EQ(result.status, failure_status);
    EXPECT_NE(result.err.find("--bogus"), std::string::npos) << result.err;
}

TEST_F(ProgramTest, RefusesAMissingSubcommand) { EXPECT_EQ(run("").status, failure_status); }

// The version, the commit it was built from (12 hex digits in a git checkout, "-dirty" with
// changes), and the version's entry in CHANGELOG.md.
TEST_F(ProgramTest, VersionNamesTheReleaseAndTheCommit) {
    const ProgramResult result = run("--version");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.out, "saccade " + std::string(saccade::version()) + " (commit " + std::string(saccade::git_commit()) + ")\n");
    EXPECT_TRUE(std::regex_match(std::string(saccade::version()), std::regex(R"(\d+\.\d+\.\d+)"))) << saccade::version();
    EXPECT_TRUE(std::regex_match(std::string(saccade::git_commit()), std::regex(R"([0-9a-f]{12}(-dirty)?|unknown)"))) << saccade::git_commit();
    const std::string changelog = read_text(fs::path(SACCADE_SOURCE_DIR) / "CHANGELOG.md");
    EXPECT_NE(changelog.find("## [" + std::string(saccade::version()) + "]"), std::string::npos);
}

TEST_F(ProgramTest, HelpNamesTheSubcommands) {
    const ProgramResult result = run("--help");
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("saliency"), std::string::npos) << result.out;
}

TEST_F(ProgramTest, SaliencyHelpExplainsEveryOption) {
    const ProgramResult result = run("saliency --help");
    EXPECT_EQ(result.status, 0) << result.err;
    for (const char* option : {"INPUT", "--out", "--backend", "--device", "--config", "--right", "--fixations", "--every",
                               "--flat", "--size", "--format", "--blur", "--center-bias", "--peer", "--quiet"})
        EXPECT_NE(result.out.find(option), std::string::npos) << option << " in:\n" << result.out;
}

}  // namespace
