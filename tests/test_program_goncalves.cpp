// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// `saccade saliency` with model goncalves: the fovea's saliency S, the disparity D of a stereo
// pair (--right) and the regions of interest, end to end through the real binary; the files hold
// what the library computes for the same inputs.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "program_fixture.hpp"
#include "program_video.hpp"
#include "run_output_checks.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace saccade::test;

class ProgramGoncalves : public ProgramFixture {
protected:
    void SetUp() override {
        ProgramFixture::SetUp();
        write_text(temp("goncalves.yaml"), "model: goncalves\n");
        left_ = cv::imread(data_file("fruits.jpg").string(), cv::IMREAD_COLOR);
        // The right camera's view: every point 8 pixels further left.
        const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -8, 0, 1, 0);
        cv::warpAffine(left_, right_, shift, left_.size(), cv::INTER_NEAREST, cv::BORDER_REFLECT_101);
        ASSERT_TRUE(cv::imwrite(temp("right.png").string(), right_));
    }

    ProgramResult saliency(const fs::path& input, const std::string& options) const {
        return run("saliency " + quoted(input) + " --out " + quoted(out()) + " --config " + quoted(temp("goncalves.yaml")) + " " +
                   options);
    }

    // S, or D, of the default goncalves configuration on the CPU, the fovea at the image centre.
    saccade::FoveaMaps library_maps(const cv::Mat& right) const {
        saccade::Config config;
        config.model = saccade::Model::goncalves;
        saccade::FoveaPipeline pipeline(config, saccade::Backend::cpu);
        saccade::FoveaInputs inputs;
        inputs.right = right;
        const saccade::FoveaMaps& f = pipeline.process(left_, inputs);
        return {.windows = f.windows, .D = f.D.clone(), .S = f.S.clone(), .size = f.size};
    }

    cv::Mat left_, right_;
};

cv::Mat read_float(const fs::path& file) {
    const cv::Mat map = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(map.type(), CV_32F) << file;
    return map;
}

void expect_fixations_inside(const json& record, cv::Size size) {
    for (const json& f : record["fixations"]) {
        expect_inside(f, size);
        EXPECT_GT(f["value"], 0.0);
        EXPECT_GE(f["level"], 0);
        EXPECT_LT(f["level"], 4);
    }
}

TEST_F(ProgramGoncalves, AStereoImageWritesSalienceDisparityHeatmapAndTheRegionsOfInterest) {
    const ProgramResult result = saliency(data_file("fruits.jpg"), "--right " + quoted(temp("right.png")) + " --fixations 3");
    ASSERT_EQ(result.status, 0) << result.err;
    const fs::path folder = out() / "fruits";
    const saccade::FoveaMaps expected = library_maps(right_);
    const cv::Mat S = read_float(folder / "fovea_saliency.tiff"), D = read_float(folder / "disparity.tiff");
    ASSERT_EQ(S.size(), cv::Size(16, 4 * 16));
    EXPECT_EQ(cv::norm(S, expected.S, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(D, expected.D, cv::NORM_INF), 0);
    EXPECT_GT(cv::countNonZero(D), 0);
    const cv::Mat heatmap = cv::imread((folder / "heatmap.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(heatmap.size(), left_.size());
    EXPECT_EQ(heatmap.type(), CV_8UC3);

    const std::vector<json> records = result.records();
    ASSERT_EQ(records.size(), 1u);
    const json& r = records[0];
    EXPECT_EQ(r["model"], "goncalves");
    EXPECT_EQ(r["stereo"], true);
    EXPECT_EQ(r["width"], left_.cols);
    EXPECT_EQ(r["levels"], 4);
    ASSERT_EQ(r["fixations"].size(), 3u);
    expect_fixations_inside(r, left_.size());
    // The first lies in the level-0 cell of the largest S (the fovea at the centre); a region is
    // never attended twice in a row.
    cv::Point region;
    cv::minMaxLoc(expected.S.rowRange(0, expected.size), nullptr, nullptr, nullptr, &region);
    const cv::Point2f first(r["fixations"][0]["x"].get<float>(), r["fixations"][0]["y"].get<float>());
    EXPECT_TRUE(cv::Rect2f(saccade::cell_rect(expected.windows[0], expected.size, region)).contains(first)) << first;
    for (int k = 1; k < 3; ++k)
        EXPECT_FALSE(r["fixations"][k]["x"] == r["fixations"][k - 1]["x"] && r["fixations"][k]["y"] == r["fixations"][k - 1]["y"]) << k;
}

TEST_F(ProgramGoncalves, WithoutARightImageThereIsNoDisparity) {
    const ProgramResult result = saliency(data_file("fruits.jpg"), "--fixations 1");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(cv::norm(read_float(out() / "fruits" / "fovea_saliency.tiff"), library_maps(cv::Mat()).S, cv::NORM_INF), 0);
    EXPECT_FALSE(fs::exists(out() / "fruits" / "disparity.tiff"));
    EXPECT_EQ(result.records().at(0)["stereo"], false);
}

TEST_F(ProgramGoncalves, AVideoIsOneSequenceWithOneRegionOfInterestAFrame) {
    const fs::path video = temp("short.avi");
    const cv::Size size = write_test_video(video, 5);
    const ProgramResult result = saliency(video, "--every 2");
    ASSERT_EQ(result.status, 0) << result.err;
    const std::vector<json> records = result.records();
    ASSERT_EQ(records.size(), 5u);
    for (int frame = 0; frame < 5; ++frame) {
        SCOPED_TRACE(frame);
        EXPECT_EQ(records[frame]["frame"], frame);
        ASSERT_EQ(records[frame]["fixations"].size(), 1u);
        expect_fixations_inside(records[frame], size);
        EXPECT_EQ(fs::exists(frame_file(out() / "short", frame, "fovea_saliency")), frame % 2 == 0);
        EXPECT_FALSE(fs::exists(frame_file(out() / "short", frame, "disparity")));
        if (frame > 0) EXPECT_NE(records[frame]["fixations"][0], records[frame - 1]["fixations"][0]) << "the fovea moves on";
    }
}

TEST_F(ProgramGoncalves, AStereoVideoNeedsARightVideoAsLong) {
    const fs::path video = temp("short.avi"), right = temp("right.avi");
    write_test_video(video, 4);
    write_test_video(right, 2);
    const ProgramResult result = saliency(video, "--right " + quoted(right));
    expect_failure(result, "the right video ends at frame 2, before the left one");
    EXPECT_EQ(result.records().size(), 2u);
    EXPECT_TRUE(fs::exists(frame_file(out() / "short", 1, "disparity")));
}

TEST_F(ProgramGoncalves, RefusesARightImageThatDoesNotFit) {
    const fs::path fruits = data_file("fruits.jpg");
    ASSERT_TRUE(cv::imwrite(temp("small.png").string(), cv::Mat(100, 120, CV_8UC3, cv::Scalar::all(9))));
    expect_failure(saliency(fruits, "--right " + quoted(temp("small.png"))), "fovea input right is 120×100 CV_8UC3");
    expect_failure(saliency(fruits, "--right " + quoted(temp("missing.png"))), "--right " + temp("missing.png").string() + ": no such file");
    expect_failure(saliency(fruits, "--right " + quoted(temp("right.png")) + " " + quoted(temp("right.png"))),
                   "--right names 2 files for 1 inputs");
    const ProgramResult itti = run("saliency " + quoted(fruits) + " --out " + quoted(out()) + " --right " + quoted(temp("right.png")));
    expect_failure(itti, "--right: a stereo pair's right image is for model goncalves");
}

// `saccade run` with model goncalves: the fovea follows its own fixations, with the outputs of
// the Itti run; the task file is the Itti controller's and is refused here, required there.
TEST_F(ProgramGoncalves, RunFollowsItsOwnFixationsWithTheOutputsOfARun) {
    const fs::path video = temp("short.avi");
    const cv::Size size = write_test_video(video, 12);
    const ProgramResult result =
        run("run --input " + quoted(video) + " --config " + quoted(temp("goncalves.yaml")) + " --out " + quoted(out()) + " --quiet");
    ASSERT_EQ(result.status, 0) << result.err;
    expect_complete_outputs(out(), 12);
    const std::vector<json> lines = json_lines(read_text(out() / "timeline.jsonl"));
    EXPECT_EQ(lines[0]["fovea"]["x"], size.width / 2.0) << "the first fovea at the image centre";
    for (std::size_t i = 0; i < lines.size(); ++i) {
        ASSERT_FALSE(lines[i]["fixation"].is_null()) << "a region of interest every frame";
        EXPECT_EQ(lines[i]["behaviour"], "monitor") << "goncalves.profile's default";
        EXPECT_GT(lines[i]["ms"]["fovea"].get<double>(), 0.0);
        if (i == 0) continue;
        EXPECT_EQ(lines[i]["fovea"]["x"], lines[i - 1]["fixation"]["x"]) << "frame " << i << ": the fovea follows the last fixation";
        EXPECT_EQ(lines[i]["fovea"]["y"], lines[i - 1]["fixation"]["y"]) << "frame " << i;
    }
    const json summary = json::parse(read_text(out() / "summary.json"));
    EXPECT_EQ(summary["model"], "goncalves");
    EXPECT_EQ(summary["fixations"], 12);

    expect_failure(run("run --input " + quoted(video) + " --config " + quoted(temp("goncalves.yaml")) + " --task " +
                       quoted(fs::path(SACCADE_SOURCE_DIR) / "examples" / "tasks" / "vtest_people.yaml") + " --out " + quoted(out())),
                   "model goncalves runs the fovea");
    expect_failure(run("run --input " + quoted(video) + " --out " + quoted(out())), "--task is required for model itti");
}

}  // namespace
