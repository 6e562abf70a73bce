// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// `saccade saliency --flat` and `saccade eval` end to end: benchmark outputs, folders and batches
// with a bad file among them, the matching of maps to fixations by stem and its errors.
#include <filesystem>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "program_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace saccade::test;

// A 320 × 256 photograph-like image: blobs of random colours on a grey ramp.
cv::Mat make_image(unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> x(0, 319), y(0, 255), value(0, 255), radius(5, 30);
    cv::Mat image(256, 320, CV_8UC3);
    for (int row = 0; row < image.rows; ++row) image.row(row).setTo(cv::Scalar::all(60 + row / 4));
    for (int i = 0; i < 12; ++i)
        cv::circle(image, {x(random), y(random)}, radius(random), cv::Scalar(value(random), value(random), value(random)), cv::FILLED);
    return image;
}

// Fixation densities: Gaussian blobs around a few points, as grey 8-bit images.
cv::Mat make_density(unsigned seed, cv::Size size) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> x(20, size.width - 20), y(20, size.height - 20);
    cv::Mat d(size, CV_32F, cv::Scalar(0));
    for (int i = 0; i < 4; ++i) d.at<float>(y(random), x(random)) = 1;
    cv::GaussianBlur(d, d, {0, 0}, 12);
    cv::Mat grey;
    d.convertTo(grey, CV_8U, 255.0 / cv::norm(d, cv::NORM_INF));
    return grey;
}

class EvalProgramTest : public ProgramFixture {
protected:
    // images/ and fixmaps/ of `count` stems img0 … in fixations(), the images also in images().
    void make_dataset(int count) {
        fs::create_directories(fixations() / "fixmaps");
        fs::create_directories(images());
        for (int i = 0; i < count; ++i) {
            const std::string stem = "img" + std::to_string(i);
            const cv::Mat image = make_image(i + 1);
            ASSERT_TRUE(cv::imwrite((images() / (stem + ".png")).string(), image));
            ASSERT_TRUE(cv::imwrite((fixations() / "fixmaps" / (stem + ".png")).string(), make_density(i + 7, image.size())));
        }
    }
    fs::path fixations() const { return temp("fix"); }
    fs::path images() const { return temp("fix") / "images"; }
    fs::path predictions() const { return temp("pred"); }

    ProgramResult eval(const fs::path& maps, const std::string& options = "") const {
        return run("eval " + quoted(maps) + " --fixations " + quoted(fixations()) + " --quiet " + options);
    }
    json eval_json(const fs::path& maps, const std::string& options = "") const {
        const fs::path file = temp("eval.json");
        const ProgramResult result = eval(maps, "--json " + quoted(file) + " " + options);
        EXPECT_EQ(result.status, 0) << result.err;
        return json::parse(read_text(file));
    }
};

TEST_F(EvalProgramTest, FlatWritesOneMapPerImageOfAFolderAtTheInputSize) {
    make_dataset(3);
    const ProgramResult result = run("saliency " + quoted(images()) + " --flat --out " + quoted(predictions()));
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(result.records().size(), 3u);
    int files = 0;
    for (const auto& entry : fs::directory_iterator(predictions())) {
        ++files;
        EXPECT_EQ(entry.path().extension(), ".tiff");
        const cv::Mat map = cv::imread(entry.path().string(), cv::IMREAD_UNCHANGED);
        EXPECT_EQ(map.type(), CV_32F);
        EXPECT_EQ(map.size(), cv::Size(320, 256));
    }
    EXPECT_EQ(files, 3);  // nothing else
}

TEST_F(EvalProgramTest, FlatWithSizeMapAndEachFormat) {
    make_dataset(1);
    const fs::path image = images() / "img0.png";
    ASSERT_EQ(run("saliency " + quoted(image) + " --flat --size map --format npy --out " + quoted(predictions())).status, 0);
    EXPECT_TRUE(fs::exists(predictions() / "img0.npy"));
    EXPECT_EQ(fs::file_size(predictions() / "img0.npy"), 128u + 20 * 16 * 4);  // header, then 20 × 16 floats
    ASSERT_EQ(run("saliency " + quoted(image) + " --flat --format png --out " + quoted(temp("png"))).status, 0);
    const cv::Mat png = cv::imread((temp("png") / "img0.png").string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(png.type(), CV_8U);
    double peak = 0;
    cv::minMaxLoc(png, nullptr, &peak);
    EXPECT_EQ(peak, 255);  // scaled to the map's maximum
}

// The maps in every format score the same: eval reads what saliency writes.
TEST_F(EvalProgramTest, EvalReadsEveryFormatSaliencyWrites) {
    make_dataset(3);
    json figures[2];
    int k = 0;
    for (const char* format : {"tiff", "npy"}) {
        const fs::path maps = temp(format);
        ASSERT_EQ(run("saliency " + quoted(images()) + " --flat --quiet --format " + format + " --out " + quoted(maps)).status, 0);
        figures[k++] = eval_json(maps);
    }
    for (const char* metric : {"AUC_Judd", "sAUC", "NSS", "CC", "KL", "SIM"})
        EXPECT_NEAR(figures[0]["metrics"][metric].get<double>(), figures[1]["metrics"][metric].get<double>(), 1e-9) << metric;
}

// The density itself as the prediction: CC 1, SIM 1, KL 0, for every image.
TEST_F(EvalProgramTest, ADensityPredictsItselfPerfectly) {
    make_dataset(3);
    fs::copy(fixations() / "fixmaps", predictions());
    const json result = eval_json(predictions());
    EXPECT_EQ(result["n"], 3);
    EXPECT_NEAR(result["metrics"]["CC"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(result["metrics"]["SIM"].get<double>(), 1.0, 1e-9);
    EXPECT_NEAR(result["metrics"]["KL"].get<double>(), 0.0, 1e-9);
    EXPECT_GT(result["metrics"]["AUC_Judd"].get<double>(), 0.9);
    for (const char* stem : {"img0", "img1", "img2"}) EXPECT_TRUE(result["per_image"].contains(stem)) << stem;
    for (const char* metric : {"AUC_Judd", "sAUC", "NSS", "CC", "KL", "SIM"}) EXPECT_TRUE(result["std"].contains(metric));
}

// --center-bias 1 is the prior alone, whatever the map; --blur moves a perfect map off CC 1.
TEST_F(EvalProgramTest, PostprocessingBeforeScoring) {
    make_dataset(2);
    fs::copy(fixations() / "fixmaps", predictions());
    fs::create_directories(temp("flat"));
    for (const char* stem : {"img0", "img1"})
        cv::imwrite((temp("flat") / (std::string(stem) + ".png")).string(), cv::Mat(256, 320, CV_8U, cv::Scalar(9)));
    const json prior_over_density = eval_json(predictions(), "--center-bias 1");
    const json prior_over_constant = eval_json(temp("flat"), "--center-bias 1");
    for (const char* metric : {"AUC_Judd", "sAUC", "NSS", "CC", "KL", "SIM"})
        EXPECT_NEAR(prior_over_density["metrics"][metric].get<double>(), prior_over_constant["metrics"][metric].get<double>(), 1e-9)
            << metric;
    EXPECT_EQ(prior_over_density["center_bias"], 1.0);
    const json blurred = eval_json(predictions(), "--blur 0.05");
    EXPECT_LT(blurred["metrics"]["CC"].get<double>(), 0.99);
}

TEST_F(EvalProgramTest, NamesAStemWithoutAMap) {
    make_dataset(2);
    fs::create_directories(predictions());
    fs::copy(fixations() / "fixmaps" / "img0.png", predictions() / "img0.png");
    expect_failure(eval(predictions()), "'img1'");
}

TEST_F(EvalProgramTest, NamesAMapWithoutFixations) {
    make_dataset(1);
    fs::copy(fixations() / "fixmaps", predictions());
    fs::copy(predictions() / "img0.png", predictions() / "stray.png");
    expect_failure(eval(predictions()), "'stray'");
}

TEST_F(EvalProgramTest, RefusesTwoMapsOfOneStem) {
    make_dataset(1);
    fs::copy(fixations() / "fixmaps", predictions());
    fs::copy(predictions() / "img0.png", predictions() / "img0.tiff");
    expect_failure(eval(predictions()), "same stem 'img0'");
}

TEST_F(EvalProgramTest, RefusesAFolderWithoutFixations) {
    fs::create_directories(predictions());
    fs::create_directories(fixations());
    expect_failure(eval(predictions()), "neither fixmaps/");
}

// fixpts/ as CSV rows, sized by images/: AUC-Judd and NSS, no distribution metrics.
TEST_F(EvalProgramTest, ScoresCsvPointsSizedByTheImages) {
    make_dataset(2);
    fs::remove_all(fixations() / "fixmaps");
    fs::create_directories(fixations() / "fixpts");
    write_text(fixations() / "fixpts" / "img0.csv", "x,y\n10,20\n300,200\n");
    write_text(fixations() / "fixpts" / "img1.csv", "160,128\n");
    ASSERT_EQ(run("saliency " + quoted(images()) + " --flat --quiet --out " + quoted(predictions())).status, 0);
    const json result = eval_json(predictions());
    EXPECT_TRUE(result["metrics"]["AUC_Judd"].is_number());
    EXPECT_TRUE(result["metrics"]["sAUC"].is_number());
    EXPECT_TRUE(result["metrics"]["CC"].is_null());
    EXPECT_EQ(result["ground_truth"], "points");
}

TEST_F(EvalProgramTest, NamesACsvRowOutsideItsImage) {
    make_dataset(1);
    fs::remove_all(fixations() / "fixmaps");
    fs::create_directories(fixations() / "fixpts");
    write_text(fixations() / "fixpts" / "img0.csv", "10,20\n320,5\n");
    fs::create_directories(predictions());
    fs::copy(images() / "img0.png", predictions() / "img0.png");
    expect_failure(eval(predictions()), "img0.csv:2");
}

// One bad file among many: reported as it is met, the others written, exit status 2 at the end.
TEST_F(EvalProgramTest, FlatOnAFolderWithABadFileWritesTheOthers) {
    make_dataset(3);
    write_text(images() / "img1b.png", "not a png");
    const ProgramResult result = run("saliency " + quoted(images()) + " --flat --out " + quoted(predictions()));
    expect_failure(result, "1 of 4 inputs failed");
    EXPECT_NE(result.err.find("img1b.png: not an image"), std::string::npos) << result.err;
    EXPECT_EQ(result.records().size(), 3u);
    for (const char* stem : {"img0", "img1", "img2"}) EXPECT_TRUE(fs::exists(predictions() / (std::string(stem) + ".tiff"))) << stem;
    EXPECT_FALSE(fs::exists(predictions() / "img1b.tiff"));
}

TEST_F(EvalProgramTest, RefusesTwoInputsOfOneStemInFlatOutput) {
    make_dataset(1);
    cv::imwrite(temp("img0.jpg").string(), make_image(3));
    const ProgramResult result =
        run("saliency " + quoted(images() / "img0.png") + " " + quoted(temp("img0.jpg")) + " --flat --out " + quoted(predictions()));
    expect_failure(result, "1 of 2 inputs failed");
    EXPECT_NE(result.err.find("overwrite"), std::string::npos) << result.err;
}

TEST_F(EvalProgramTest, PeerWritesSpectralResidualMapsTheSameWay) {
    make_dataset(2);
    const ProgramResult result = run("saliency " + quoted(images()) + " --flat --peer spectral_residual --out " + quoted(predictions()));
    ASSERT_EQ(result.status, 0) << result.err;
    for (const json& record : result.records()) EXPECT_EQ(record["peer"], "spectral_residual");
    const json figures = eval_json(predictions());
    EXPECT_EQ(figures["n"], 2);
}

TEST_F(EvalProgramTest, RefusesABlurOutOfRange) {
    make_dataset(1);
    expect_failure(run("saliency " + quoted(images()) + " --flat --blur 2 --out " + quoted(predictions())), "--blur");
    expect_failure(eval(images(), "--center-bias -1"), "--center-bias");
}

TEST_F(EvalProgramTest, EvalHelpExplainsEveryOption) {
    const ProgramResult result = run("eval --help");
    EXPECT_EQ(result.status, 0) << result.err;
    for (const char* option : {"PRED_DIR", "--fixations", "--json", "--blur", "--center-bias", "fixmaps/", "fixpts/"})
        EXPECT_NE(result.out.find(option), std::string::npos) << option << " in:\n" << result.out;
}

}  // namespace
