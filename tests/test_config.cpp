// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The configuration loader: defaults, every key, derived B, range checks and error messages.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "goncalves_test_support.hpp"
#include "saccade/config.hpp"
#include "saccade/error.hpp"

namespace saccade {
namespace {

// A gtest predicate (tests link GoogleTest without GoogleMock): the message shows both strings.
::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
    if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

using test::error_of;

std::string parse_error(const std::string& yaml) {
    return error_of([&] { parse_config(yaml, "test.yaml"); });
}

// Config has no operator==: compare field by field, so that a failure names the field.
void expect_same(const TaskWeights& a, const TaskWeights& b, Profile profile) {
    const std::array<float, 9> x{a.D, a.I0, a.I1, a.I2, a.M, a.E, a.P, a.T, a.H}, y{b.D, b.I0, b.I1, b.I2, b.M, b.E, b.P, b.T, b.H};
    EXPECT_EQ(x, y) << "goncalves.profiles." << to_string(profile);
}

void expect_same(const Config& a, const Config& b) {
    EXPECT_EQ(a.model, b.model);
    EXPECT_EQ(a.goncalves.levels, b.goncalves.levels);
    EXPECT_EQ(a.goncalves.size, b.goncalves.size);
    EXPECT_EQ(a.goncalves.sigma, b.goncalves.sigma);
    EXPECT_EQ(a.goncalves.disparity_range, b.goncalves.disparity_range);
    EXPECT_EQ(a.goncalves.disparity_patch, b.goncalves.disparity_patch);
    EXPECT_EQ(a.goncalves.profile, b.goncalves.profile);
    for (const Profile p : all_profiles) expect_same(a.goncalves.profiles[p], b.goncalves.profiles[p], p);
    EXPECT_EQ(a.channels.intensity_threshold, b.channels.intensity_threshold);
    EXPECT_EQ(a.feature_maps.centers, b.feature_maps.centers);
    EXPECT_EQ(a.feature_maps.deltas, b.feature_maps.deltas);
    EXPECT_EQ(a.feature_maps.map_level, b.feature_maps.map_level);
    EXPECT_EQ(a.feature_maps.adapt, b.feature_maps.adapt);
    EXPECT_EQ(a.gabor.orientations, b.gabor.orientations);
    EXPECT_EQ(a.gabor.size, b.gabor.size);
    EXPECT_EQ(a.gabor.sigma, b.gabor.sigma);
    EXPECT_EQ(a.gabor.wavelength, b.gabor.wavelength);
    EXPECT_EQ(a.normalize.ceiling, b.normalize.ceiling);
    EXPECT_EQ(a.normalize.local_max_threshold, b.normalize.local_max_threshold);
    EXPECT_EQ(a.normalize.flat_range, b.normalize.flat_range);
    EXPECT_EQ(a.normalize.method, b.normalize.method);
    EXPECT_EQ(a.normalize.iterations, b.normalize.iterations);
    EXPECT_EQ(a.normalize.sigma_ex, b.normalize.sigma_ex);
    EXPECT_EQ(a.normalize.sigma_inh, b.normalize.sigma_inh);
    EXPECT_EQ(a.normalize.c_ex, b.normalize.c_ex);
    EXPECT_EQ(a.normalize.c_inh, b.normalize.c_inh);
    EXPECT_EQ(a.normalize.C_inh, b.normalize.C_inh);
    EXPECT_EQ(a.saliency.blur, b.saliency.blur);
    EXPECT_EQ(a.weights.intensity, b.weights.intensity);
    EXPECT_EQ(a.weights.color, b.weights.color);
    EXPECT_EQ(a.weights.orientation, b.weights.orientation);
    EXPECT_EQ(a.surprise.A, b.surprise.A);
    EXPECT_EQ(a.surprise.B, b.surprise.B);
    EXPECT_EQ(a.surprise.xi, b.surprise.xi);
    EXPECT_EQ(a.surprise.formula, b.surprise.formula);
    EXPECT_EQ(a.surprise.memory, b.surprise.memory);
    EXPECT_EQ(a.fixations.ior_radius, b.fixations.ior_radius);
}

// A file in the test's temporary folder, removed at the end of the test.
class TempFile {
public:
    TempFile(const std::string& name, const std::string& text)
        : path_(std::filesystem::path(::testing::TempDir()) / (std::to_string(::getpid()) + "_" + name)) {
        std::ofstream(path_) << text;
    }
    ~TempFile() { std::filesystem::remove(path_); }
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

TEST(Config, DefaultsAreThePaperValuesAndValid) {
    const Config config;
    EXPECT_NO_THROW(validate(config));
    EXPECT_FLOAT_EQ(config.channels.intensity_threshold, 0.1f);
    EXPECT_EQ(config.feature_maps.centers, (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(config.feature_maps.deltas, (std::vector<int>{3, 4}));
    EXPECT_EQ(config.feature_maps.map_level, 4);
    EXPECT_EQ(config.gabor.orientations, 4);
    EXPECT_EQ(config.gabor.size, 9);
    EXPECT_FLOAT_EQ(config.gabor.sigma, 2.0f);
    EXPECT_FLOAT_EQ(config.gabor.wavelength, 6.0f);
    EXPECT_FLOAT_EQ(config.normalize.ceiling, 1.0f);
    EXPECT_FLOAT_EQ(config.normalize.local_max_threshold, 0.1f);
    EXPECT_FLOAT_EQ(config.weights.intensity, 1.0f);
    EXPECT_FLOAT_EQ(config.weights.color, 1.0f);
    EXPECT_FLOAT_EQ(config.weights.orientation, 1.0f);
    EXPECT_FLOAT_EQ(config.surprise.A, 1.0f);
    EXPECT_FLOAT_EQ(config.surprise.xi, 0.7f);
    // B is the fixed point of β ← ξβ + 1.
    EXPECT_FLOAT_EQ(config.surprise.xi * config.surprise.B + 1.0f, config.surprise.B);
    EXPECT_EQ(config.surprise.formula, SurpriseFormula::exact);
    // Not the paper's eqs. 2 and 4 (`paper`), under which an object that leaves is no surprise:
    // docs/configuration.md says why.
    EXPECT_EQ(config.surprise.memory, SurpriseMemory::accumulate);
    EXPECT_FLOAT_EQ(config.fixations.ior_radius, 1.0f / 6.0f);
}

// A task profile as the Itti model's w_f: intensity from order 0, orientation from the two
// derivative orders, colour kept from the base weights.
TEST(Config, IttiWeightsOfATaskProfile) {
    const WeightsConfig base{.intensity = 1, .color = 0.25f, .orientation = 1};
    const WeightsConfig w = itti_weights(TaskWeights{.I0 = 3, .I1 = 1, .I2 = 2}, base);
    EXPECT_EQ(w.intensity, 3.0f);
    EXPECT_EQ(w.orientation, 1.5f);
    EXPECT_EQ(w.color, 0.25f);
}

TEST(Config, LevelsAndMinFrameSideFollowTheScales) {
    Config config;
    EXPECT_EQ(config.levels(), 9);  // levels 0 … 8: s = 4 + 4
    EXPECT_EQ(config.min_frame_side(), 64);  // adapt: two octaves lower, c = 0, 1, 2
    config.feature_maps.adapt = false;
    EXPECT_EQ(config.min_frame_side(), 256);
    config.feature_maps.centers = {1, 2};
    config.feature_maps.deltas = {2};
    EXPECT_EQ(config.levels(), 5);
    EXPECT_EQ(config.min_frame_side(), 16);
}

// A frame smaller than the pyramid's 256 pixels takes the scales an octave lower per halving.
TEST(Config, ScalesAdaptToTheFrame) {
    const Config config;
    EXPECT_EQ(config.for_frame(640, 480).feature_maps.centers, (std::vector<int>{2, 3, 4}));
    EXPECT_EQ(config.for_frame(256, 300).feature_maps.map_level, 4);
    for (const auto& [w, h] : {std::pair{320, 240}, {259, 194}, {200, 150}, {130, 128}}) {
        const FeatureMapsConfig f = config.for_frame(w, h).feature_maps;
        EXPECT_EQ(f.centers, (std::vector<int>{1, 2, 3})) << w << "x" << h;
        EXPECT_EQ(f.deltas, (std::vector<int>{3, 4}));
        EXPECT_EQ(f.map_level, 3);
        EXPECT_FALSE(f.adapt);
    }
    EXPECT_EQ(config.for_frame(64, 100).feature_maps.centers, (std::vector<int>{0, 1, 2}));
    EXPECT_EQ(config.for_frame(64, 100).feature_maps.map_level, 2);
    EXPECT_THROW(config.for_frame(63, 100), Error);
}

// A file that names the scales means them: adapt goes off unless the file sets it too.
TEST(Config, AFileThatNamesTheScalesTurnsAdaptOff) {
    EXPECT_TRUE(parse_config("normalize: {ceiling: 2}").feature_maps.adapt);
    EXPECT_FALSE(parse_config("feature_maps: {centers: [2, 3]}").feature_maps.adapt);
    EXPECT_TRUE(parse_config("feature_maps: {centers: [2, 3], adapt: true}").feature_maps.adapt);
    EXPECT_THROW(parse_config("feature_maps: {centers: [2, 3, 4]}").for_frame(200, 150), Error);
}

TEST(Config, EveryKeyParsesIntoItsField) {
    const Config config = parse_config(R"(
channels:
  intensity_threshold: 0.2
feature_maps:
  centers: [1, 2]
  deltas: [2, 3, 5]
  map_level: 3
gabor:
  orientations: 8
  size: 11
  sigma: 3.5
  wavelength: 8
normalize:
  ceiling: 2.5
  local_max_threshold: 0.25
weights:
  intensity: 0.5
  color: 2
  orientation: 0
surprise:
  A: 2
  B: 4
  xi: 0.5
  formula: as_printed
  memory: accumulate
fixations:
  ior_radius: 0.25
)");
    EXPECT_FLOAT_EQ(config.channels.intensity_threshold, 0.2f);
    EXPECT_EQ(config.feature_maps.centers, (std::vector<int>{1, 2}));
    EXPECT_EQ(config.feature_maps.deltas, (std::vector<int>{2, 3, 5}));
    EXPECT_EQ(config.feature_maps.map_level, 3);
    EXPECT_EQ(config.gabor.orientations, 8);
    EXPECT_EQ(config.gabor.size, 11);
    EXPECT_FLOAT_EQ(config.gabor.sigma, 3.5f);
    EXPECT_FLOAT_EQ(config.gabor.wavelength, 8.0f);
    EXPECT_FLOAT_EQ(config.normalize.ceiling, 2.5f);
    EXPECT_FLOAT_EQ(config.normalize.local_max_threshold, 0.25f);
    EXPECT_FLOAT_EQ(config.weights.intensity, 0.5f);
    EXPECT_FLOAT_EQ(config.weights.color, 2.0f);
    EXPECT_FLOAT_EQ(config.weights.orientation, 0.0f);
    EXPECT_FLOAT_EQ(config.surprise.A, 2.0f);
    EXPECT_FLOAT_EQ(config.surprise.B, 4.0f);  // given: not derived from xi
    EXPECT_FLOAT_EQ(config.surprise.xi, 0.5f);
    EXPECT_EQ(config.surprise.formula, SurpriseFormula::as_printed);
    EXPECT_EQ(config.surprise.memory, SurpriseMemory::accumulate);
    EXPECT_FLOAT_EQ(config.fixations.ior_radius, 0.25f);
    EXPECT_EQ(config.levels(), 8);
}

TEST(Config, AbsentKeysKeepTheirDefaults) {
    expect_same(parse_config(""), Config{});
    expect_same(parse_config("# only a comment\n"), Config{});
    expect_same(parse_config("surprise:\n  # all commented out\n"), Config{});

    const Config config = parse_config("gabor:\n  size: 7\n");
    Config expected;
    expected.gabor.size = 7;
    expect_same(config, expected);
}

TEST(Config, BIsDerivedFromXiWhenAbsent) {
    EXPECT_FLOAT_EQ(parse_config("surprise:\n  xi: 0.5\n").surprise.B, 2.0f);
    EXPECT_FLOAT_EQ(parse_config("surprise:\n  xi: 0.9\n").surprise.B, 10.0f);
    EXPECT_FLOAT_EQ(parse_config("surprise:\n  xi: 0.5\n  B: 7\n").surprise.B, 7.0f);
    const Config only_B = parse_config("surprise:\n  B: 7\n");
    EXPECT_FLOAT_EQ(only_B.surprise.B, 7.0f);
    EXPECT_FLOAT_EQ(only_B.surprise.xi, 0.7f);
}

TEST(Config, RangeErrorMessageNamesSourceKeyValueAndRange) {
    EXPECT_EQ(error_of([] { parse_config("surprise:\n  xi: 1.5\n", "config.yaml"); }),
              "config.yaml: surprise.xi = 1.5 is out of range: allowed 0 < xi < 1");
}

struct RangeCase {
    std::string yaml;
    std::string key;    // the full key the message must name
    std::string value;  // the value as the message prints it
};

TEST(Config, EveryOutOfRangeValueIsRejectedNamingItsKey) {
    const std::vector<RangeCase> cases{
        {"channels: {intensity_threshold: -0.1}", "channels.intensity_threshold", "-0.1"},
        {"channels: {intensity_threshold: 1}", "channels.intensity_threshold", "1"},
        {"channels: {intensity_threshold: .nan}", "channels.intensity_threshold", "nan"},
        {"feature_maps: {centers: []}", "feature_maps.centers", "[]"},
        {"feature_maps: {centers: [-1, 2]}", "feature_maps.centers", "[-1, 2]"},
        {"feature_maps: {centers: [3, 2]}", "feature_maps.centers", "[3, 2]"},
        {"feature_maps: {centers: [2, 2, 3]}", "feature_maps.centers", "[2, 2, 3]"},
        {"feature_maps: {centers: [2, 2000000000]}", "feature_maps.centers", "[2, 2000000000]"},
        {"feature_maps: {deltas: []}", "feature_maps.deltas", "[]"},
        {"feature_maps: {deltas: [0, 3]}", "feature_maps.deltas", "[0, 3]"},
        {"feature_maps: {deltas: [4, 3, 4]}", "feature_maps.deltas", "[4, 3, 4]"},
        {"feature_maps: {centers: [2, 3, 8], deltas: [3, 4]}", "feature_maps.deltas", "13"},
        {"feature_maps: {map_level: -1}", "feature_maps.map_level", "-1"},
        {"feature_maps: {map_level: 9}", "feature_maps.map_level", "9"},
        {"gabor: {orientations: 0}", "gabor.orientations", "0"},
        {"gabor: {orientations: 17}", "gabor.orientations", "17"},
        {"gabor: {size: 8}", "gabor.size", "8"},
        {"gabor: {size: 1}", "gabor.size", "1"},
        {"gabor: {size: 33}", "gabor.size", "33"},
        {"gabor: {sigma: 0}", "gabor.sigma", "0"},
        {"gabor: {sigma: 9.5}", "gabor.sigma", "9.5"},
        {"gabor: {sigma: .inf}", "gabor.sigma", "inf"},
        {"gabor: {wavelength: 1.5}", "gabor.wavelength", "1.5"},
        {"gabor: {wavelength: .inf}", "gabor.wavelength", "inf"},
        {"normalize: {ceiling: 0}", "normalize.ceiling", "0"},
        {"normalize: {ceiling: -1}", "normalize.ceiling", "-1"},
        {"normalize: {local_max_threshold: 1}", "normalize.local_max_threshold", "1"},
        {"normalize: {local_max_threshold: -0.5}", "normalize.local_max_threshold", "-0.5"},
        {"normalize: {flat_range: -1}", "normalize.flat_range", "-1"},
        {"weights: {intensity: -1}", "weights.intensity", "-1"},
        {"weights: {color: -0.5}", "weights.color", "-0.5"},
        {"weights: {orientation: .nan}", "weights.orientation", "nan"},
        {"weights: {intensity: 0, color: 0, orientation: 0}", "weights.orientation", "0"},
        {"surprise: {A: 0}", "surprise.A", "0"},
        {"surprise: {A: -.inf}", "surprise.A", "-inf"},
        {"surprise: {B: 0}", "surprise.B", "0"},
        {"surprise: {B: -3}", "surprise.B", "-3"},
        {"surprise: {xi: 0}", "surprise.xi", "0"},
        {"surprise: {xi: 1}", "surprise.xi", "1"},
        {"surprise: {xi: .nan}", "surprise.xi", "nan"},
        {"fixations: {ior_radius: 0}", "fixations.ior_radius", "0"},
        {"fixations: {ior_radius: 1.5}", "fixations.ior_radius", "1.5"},
    };
    for (const RangeCase& c : cases) {
        SCOPED_TRACE(c.yaml);
        const std::string message = parse_error(c.yaml);
        EXPECT_TRUE(Contains(message, "test.yaml: "));
        EXPECT_TRUE(Contains(message, c.key));
        EXPECT_TRUE(Contains(message, " = " + c.value + " is out of range: allowed "));
    }
}

TEST(Config, ValidateChecksAStructBuiltInCode) {
    Config config;
    config.fixations.ior_radius = -0.1f;
    EXPECT_EQ(error_of([&] { validate(config); }),
              "config: fixations.ior_radius = -0.1 is out of range: allowed 0 < ior_radius <= 1");
    config = Config{};
    config.feature_maps.map_level = 8;  // the deepest of levels 0 … 8 is allowed
    EXPECT_NO_THROW(validate(config));
    config.gabor.size = 31;
    config.gabor.sigma = 31.0f;
    EXPECT_NO_THROW(validate(config));
}

TEST(Config, ANumberBeyondFloatIsRejected) {
    EXPECT_TRUE(Contains(parse_error("normalize:\n  ceiling: 1e40\n"), "normalize.ceiling: expected a number within the range"));
}

TEST(Config, UnknownKeysAreErrorsNamingTheKey) {
    const std::string typo = parse_error("surprise:\n  ksi: 0.5\n");
    EXPECT_TRUE(Contains(typo, "test.yaml:2:3: unknown key surprise.ksi"));
    EXPECT_TRUE(Contains(typo, "A, B, xi, formula, memory"));  // what the section does have
    EXPECT_TRUE(Contains(parse_error("suprise:\n  xi: 0.5\n"), "unknown key suprise"));
    EXPECT_TRUE(Contains(parse_error("surprise:\n  Xi: 0.5\n"), "unknown key surprise.Xi"));  // case matters
    // The N(·) ceiling was normalize.M, the name of the goncalves model's motion map too.
    const std::string renamed = parse_error("normalize:\n  M: 1\n");
    EXPECT_TRUE(Contains(renamed, "unknown key normalize.M"));
    EXPECT_TRUE(Contains(renamed, "ceiling"));
}

TEST(Config, AKeyGivenTwiceIsAnError) {
    EXPECT_TRUE(Contains(parse_error("surprise:\n  xi: 0.5\n  xi: 0.6\n"), "surprise.xi is given twice"));
    EXPECT_TRUE(Contains(parse_error("gabor: {size: 7}\ngabor: {size: 9}\n"), "gabor is given twice"));
}

struct TypeCase {
    std::string yaml;
    std::string expected;  // a part of the message
};

TEST(Config, WrongTypesAreErrorsNamingTheKey) {
    const std::vector<TypeCase> cases{
        {"surprise:\n  xi: abc\n", "test.yaml:2:7: surprise.xi: expected a number, got `abc`"},
        {"surprise:\n  xi:\n", "surprise.xi: expected a number, got nothing"},
        {"channels: {intensity_threshold: true}", "channels.intensity_threshold: expected a number, got `true`"},
        {"normalize: {ceiling: [1]}", "normalize.ceiling: expected a number, got a list"},
        {"gabor: {size: 9.5}", "gabor.size: expected an integer, got `9.5`"},
        {"gabor: {orientations: four}", "gabor.orientations: expected an integer"},
        {"feature_maps: {centers: 3}", "feature_maps.centers: expected a list of integers"},
        {"feature_maps: {deltas: {a: 1}}", "feature_maps.deltas: expected a list of integers"},
        {"feature_maps: {centers: [2, x, 4]}", "feature_maps.centers[1]: expected an integer, got `x`"},
        {"surprise: {formula: exakt}", "surprise.formula: expected exact or as_printed, got `exakt`"},
        {"surprise: {formula: [exact]}", "surprise.formula: expected exact or as_printed, got a list"},
        {"surprise: {memory: forever}", "surprise.memory: expected paper or accumulate, got `forever`"},
        {"surprise: 5", "surprise: expected a mapping of keys, got `5`"},
        {"- channels", "the document: expected a mapping of keys, got a list"},
        {"[a, b]: 1", "keys are plain names, got a list"},
    };
    for (const TypeCase& c : cases) {
        SCOPED_TRACE(c.yaml);
        EXPECT_TRUE(Contains(parse_error(c.yaml), c.expected));
    }
}

TEST(Config, EnumNamesRoundTrip) {
    EXPECT_EQ(to_string(SurpriseFormula::exact), "exact");
    EXPECT_EQ(to_string(SurpriseFormula::as_printed), "as_printed");
    EXPECT_EQ(to_string(SurpriseMemory::paper), "paper");
    EXPECT_EQ(to_string(SurpriseMemory::accumulate), "accumulate");
    for (const auto formula : {SurpriseFormula::exact, SurpriseFormula::as_printed})
        EXPECT_EQ(parse_config("surprise: {formula: " + to_string(formula) + "}").surprise.formula, formula);
    for (const auto memory : {SurpriseMemory::paper, SurpriseMemory::accumulate})
        EXPECT_EQ(parse_config("surprise: {memory: " + to_string(memory) + "}").surprise.memory, memory);
}

TEST(Config, MalformedYamlNamesTheFileAndPosition) {
    const TempFile file("malformed.yaml", "surprise:\n  xi: [0.5\n");
    const std::string message = error_of([&] { load_config(file.path()); });
    EXPECT_TRUE(Contains(message, file.path().string() + ":"));
    EXPECT_TRUE(Contains(message, "malformed YAML"));
    EXPECT_TRUE(std::regex_search(message, std::regex(":[0-9]+:[0-9]+: malformed YAML: .+"))) << message;

    EXPECT_TRUE(Contains(parse_error("a: b: c\n"), "test.yaml:1:5: malformed YAML"));
}

TEST(Config, AMissingFileOrAFolderNamesThePath) {
    const auto missing = std::filesystem::path(::testing::TempDir()) / "no_such_saccade_config.yaml";
    EXPECT_EQ(error_of([&] { load_config(missing); }), missing.string() + ": no such configuration file");

    const auto folder = std::filesystem::path(::testing::TempDir());
    EXPECT_TRUE(Contains(error_of([&] { load_config(folder); }), folder.string() + ": not a regular file"));
}

// (An unreadable file cannot be made in CI, which runs as root; a folder stands for a path that
// exists but cannot be read as a configuration.)
TEST(Config, AFolderInsteadOfAFileNamesThePath) {
    const auto folder = std::filesystem::temp_directory_path() / "saccade_config_folder.yaml";
    std::filesystem::create_directories(folder);
    EXPECT_EQ(error_of([&] { load_config(folder); }), folder.string() + ": not a regular file");
    std::filesystem::remove(folder);
}

TEST(Config, LoadConfigReadsAFileAndNamesItInRangeErrors) {
    const TempFile good("good.yaml", "surprise:\n  xi: 0.5\n");
    EXPECT_FLOAT_EQ(load_config(good.path()).surprise.B, 2.0f);

    const TempFile bad("bad.yaml", "surprise:\n  xi: 1.5\n");
    EXPECT_EQ(error_of([&] { load_config(bad.path()); }),
              bad.path().string() + ": surprise.xi = 1.5 is out of range: allowed 0 < xi < 1");
}

TEST(Config, GoncalvesKeysParseIntoTheirFields) {
    const Config config = parse_config(R"(
model: goncalves
goncalves:
  levels: 3
  size: 8
  sigma: 1.5
  disparity_range: 3
  disparity_patch: 2
  profile: reach
  profiles:
    search: {D: 0, I0: 2, I1: 0.5, I2: 4, M: 0, E: 1, P: 0.25, T: 2, H: 1}
)");
    EXPECT_EQ(config.model, Model::goncalves);
    EXPECT_EQ(config.goncalves.levels, 3);
    EXPECT_EQ(config.goncalves.size, 8);
    EXPECT_EQ(config.goncalves.radius(), 6);
    EXPECT_EQ(config.goncalves.disparity_range, 3);
    EXPECT_EQ(config.goncalves.disparity_patch, 2);
    EXPECT_EQ(config.goncalves.profile, Profile::reach);
    expect_same(config.goncalves.profiles.search, TaskWeights{0, 2, 0.5f, 4, 0, 1, 0.25f, 2, 1}, Profile::search);
    expect_same(config.goncalves.profiles.reach, TaskWeights{1, 1, 1, 1, 1, 3, 3, 0, 3}, Profile::reach);  // Fig. 5
    EXPECT_EQ(config.min_frame_side(), 8);
}

TEST(Config, GoncalvesRangeErrorsNameTheKey) {
    EXPECT_EQ(parse_error("goncalves:\n  size: 1\n"), "test.yaml: goncalves.size = 1 is out of range: allowed 2 <= size <= 64");
    EXPECT_EQ(parse_error("goncalves:\n  levels: 0\n"), "test.yaml: goncalves.levels = 0 is out of range: allowed 1 <= levels <= 8");
    EXPECT_TRUE(Contains(parse_error("goncalves:\n  sigma: 4\n"), "goncalves.sigma = 4 is out of range"));
    EXPECT_EQ(parse_error("goncalves:\n  disparity_range: 16\n"),
              "test.yaml: goncalves.disparity_range = 16 is out of range: allowed 1 <= disparity_range <= size − 1 = 15 (a shift within level 0)");
    EXPECT_TRUE(Contains(parse_error("goncalves:\n  size: 8\n  disparity_patch: 4\n"), "goncalves.disparity_patch = 4 is out of range"));
    EXPECT_EQ(parse_error("goncalves:\n  profiles:\n    avoid: {T: -1}\n"),
              "test.yaml: goncalves.profiles.avoid.T = -1 is out of range: allowed a weight >= 0");
    EXPECT_TRUE(Contains(parse_error("model: koch\n"), "model"));
    EXPECT_TRUE(Contains(parse_error("model: koch\n"), "itti or goncalves"));
    EXPECT_TRUE(Contains(parse_error("goncalves:\n  profile: dance\n"), "monitor or search or reach or avoid"));
    EXPECT_TRUE(Contains(parse_error("goncalves:\n  profiles:\n    monitor: {W: 1}\n"), "unknown key goncalves.profiles.monitor.W"));
}

TEST(Config, ExampleFileHoldsEveryKeyAtItsDefault) {
    const auto example = std::filesystem::path(SACCADE_SOURCE_DIR) / "examples" / "attention.yaml";
    expect_same(load_config(example), Config{});
}

}  // namespace
}  // namespace saccade

namespace saccade {
namespace {

TEST(Config, TheIterativeNormalisationAndTheBlurParseAndAreChecked) {
    const Config config = parse_config(R"(
normalize: {method: iterative, iterations: 3, sigma_ex: 0.05, sigma_inh: 0.3, c_ex: 0.6, c_inh: 1.4, C_inh: 0.01}
saliency: {blur: 0.05}
feature_maps: {adapt: false}
)");
    EXPECT_EQ(config.normalize.method, NormalizeMethod::iterative);
    EXPECT_EQ(config.normalize.iterations, 3);
    EXPECT_FLOAT_EQ(config.normalize.sigma_inh, 0.3f);
    EXPECT_FLOAT_EQ(config.normalize.C_inh, 0.01f);
    EXPECT_FLOAT_EQ(config.saliency.blur, 0.05f);
    EXPECT_FALSE(config.feature_maps.adapt);
    for (const auto& [text, key] : {std::pair{"normalize: {iterations: 0}", "normalize.iterations"},
                                    {"normalize: {sigma_ex: 0.3, sigma_inh: 0.2}", "normalize.sigma_inh"},
                                    {"normalize: {method: fancy}", "normalize.method"},
                                    {"saliency: {blur: 2}", "saliency.blur"},
                                    {"feature_maps: {adapt: maybe}", "feature_maps.adapt"}}) {
        try {
            parse_config(text);
            ADD_FAILURE() << text;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
        }
    }
}

}  // namespace
}  // namespace saccade
