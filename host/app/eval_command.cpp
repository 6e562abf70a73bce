// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/eval_command.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core/utility.hpp>

#include "app/cli_support.hpp"
#include "app/fixation_data.hpp"
#include "app/map_files.hpp"
#include "saccade/error.hpp"
#include "saccade/fixation_metrics.hpp"
#include "saccade/postprocess.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;

struct EvalOptions {
    std::string predictions, fixations, json;
    Postprocess steps;
    bool quiet = false;
};

// The metrics in the order of the table and the JSON, with their names there.
using Metric = std::optional<double> Scores::*;
const std::vector<std::pair<std::string, Metric>>& metrics() {
    static const std::vector<std::pair<std::string, Metric>> list{
        {"AUC_Judd", &Scores::auc_judd}, {"sAUC", &Scores::shuffled_auc}, {"NSS", &Scores::nss},
        {"CC", &Scores::cc},             {"KL", &Scores::kl},             {"SIM", &Scores::sim}};
    return list;
}

struct Image {
    std::string stem;
    fs::path map_file;
    const Fixations* fixations;
    Scores scores;
};

// Every ground-truth stem has one map and every map one ground truth; else the first stem that
// does not, named with its file.
std::vector<Image> match(const EvalOptions& options, const FixationFolder& truth) {
    const auto maps = files_by_stem(options.predictions, has_map_extension);
    std::vector<Image> images;
    for (const auto& [stem, fixations] : truth.images) {
        const auto map = maps.find(stem);
        if (map == maps.end())
            throw Error(fmt::format("{} has no map for '{}', which {} has fixations for", options.predictions, stem,
                                    options.fixations));
        images.push_back({stem, map->second, &fixations, {}});
    }
    for (const auto& [stem, file] : maps)
        if (!truth.images.contains(stem))
            throw Error(fmt::format("{}: {} has no fixations for its stem '{}'", file.string(), options.fixations, stem));
    return images;
}

// Each image on a thread of OpenCV's pool, a few at a time so that the progress line moves.
void score_all(std::vector<Image>& images, const EvalOptions& options) {
    std::vector<Fixations> all;
    for (const Image& image : images) all.push_back(*image.fixations);
    const ShuffledNegatives negatives(all);
    std::vector<std::string> errors(images.size());
    ProgressLine progress("eval", static_cast<long>(images.size()), options.quiet, "image");
    const int chunk = std::max(1, cv::getNumThreads());
    for (int first = 0; first < static_cast<int>(images.size()); first += chunk) {
        const int last = std::min(static_cast<int>(images.size()), first + chunk);
        cv::parallel_for_(cv::Range(first, last), [&](const cv::Range& range) {
            for (int i = range.start; i < range.end; ++i) {
                try {
                    const cv::Mat map = postprocess(read_map(images[i].map_file), options.steps);
                    images[i].scores = score(map, *images[i].fixations, negatives.of(*images[i].fixations));
                } catch (const std::exception& error) {
                    errors[i] = images[i].map_file.string() + ": " + error.what();
                }
            }
        });
        for (int i = first; i < last; ++i)
            if (!errors[i].empty()) throw Error(errors[i]);
        progress.show(last);
    }
}

struct Summary {
    std::optional<double> mean, std;
};

Summary summarise(const std::vector<Image>& images, Metric metric) {
    std::vector<double> values;
    for (const Image& image : images)
        if (image.scores.*metric) values.push_back(*(image.scores.*metric));
    if (values.empty()) return {};
    double sum = 0;
    for (double v : values) sum += v;
    const double mean = sum / static_cast<double>(values.size());
    double squares = 0;
    for (double v : values) squares += (v - mean) * (v - mean);
    // The sample standard deviation over the images (0 for one image).
    const double std = values.size() > 1 ? std::sqrt(squares / static_cast<double>(values.size() - 1)) : 0.0;
    return {mean, std};
}

Json number_or_null(const std::optional<double>& value) { return value ? Json(*value) : Json(nullptr); }

void report(const std::vector<Image>& images, const FixationFolder& truth, const EvalOptions& options) {
    Json means = Json::object(), stds = Json::object(), per_image = Json::object();
    std::cout << fmt::format("{} maps against {} ({}), blur {}, center bias {}\n\n", images.size(), options.fixations,
                             truth.describe(), options.steps.blur, options.steps.center_bias);
    std::cout << fmt::format("| {:<8} | {:>6} | {:>6} |\n| {:-<8} | {:->5}: | {:->5}: |\n", "metric", "mean", "std", "", "", "");
    for (const auto& [name, metric] : metrics()) {
        const Summary s = summarise(images, metric);
        means[name] = number_or_null(s.mean);
        stds[name] = number_or_null(s.std);
        if (s.mean) std::cout << fmt::format("| {:<8} | {:>6.3f} | {:>6.3f} |\n", name, *s.mean, *s.std);
        else std::cout << fmt::format("| {:<8} | {:>6} | {:>6} |\n", name, "–", "–");
    }
    for (const Image& image : images) {
        Json scores = Json::object();
        for (const auto& [name, metric] : metrics()) scores[name] = number_or_null(image.scores.*metric);
        per_image[image.stem] = scores;
    }
    if (!truth.density) std::cout << "\nCC, KL and SIM need fixation densities (fixmaps/).\n";
    if (images.size() < 2) std::cout << "\nShuffled AUC needs two images or more.\n";
    if (options.json.empty()) return;
    const Json document{{"n", images.size()},
                        {"ground_truth", truth.describe()},
                        {"blur", options.steps.blur},
                        {"center_bias", options.steps.center_bias},
                        {"metrics", means},
                        {"std", stds},
                        {"per_image", per_image}};
    std::ofstream file(options.json);
    file << document.dump(2) << '\n';
    if (!file) throw Error("cannot write " + options.json);
}

void run_eval(const EvalOptions& options) {
    validate(options.steps);
    std::error_code error;
    if (!fs::is_directory(options.predictions, error)) throw Error(options.predictions + ": no such folder of maps");
    const FixationFolder truth = load_fixation_folder(options.fixations);
    std::vector<Image> images = match(options, truth);
    score_all(images, options);
    report(images, truth, options);
}

}  // namespace

void add_eval_command(CLI::App& app) {
    auto options = std::make_shared<EvalOptions>();
    CLI::App* command = app.add_subcommand("eval", "Score saliency maps against human fixations (AUC-Judd, sAUC, NSS, CC, KL, SIM)");
    command->footer(
        "PRED_DIR holds one map per image, named by the image's stem: any format `saccade saliency` writes (tiff, png, "
        "npy) or any 8-bit, 16-bit or float image. FIX_DIR holds fixmaps/ (grey fixation-density images), fixpts/ "
        "(binary images of the fixated pixels, or CSV files of 0-based x,y rows) or both, and optionally images/ "
        "(which gives a CSV its image size). Each map is resized bilinearly to its ground truth. With densities only, "
        "AUC-Judd, sAUC and NSS weight every pixel by its density. A stem without a map or a map without fixations is "
        "an error naming it. docs/evaluation.md has the definitions.");
    command->add_option("PRED_DIR", options->predictions, "the folder of saliency maps")->required();
    command->add_option("--fixations", options->fixations, "the folder of human fixations (fixmaps/, fixpts/, images/)")
        ->type_name("FIX_DIR")
        ->required();
    command->add_option("--json", options->json, "also write the figures, per image and in all, as JSON")->type_name("FILE");
    add_postprocess_options(*command, options->steps, "each map, before it is scored");
    command->add_flag("--quiet", options->quiet, "no progress line on stderr");
    command->callback([options] { run_eval(*options); });
}

}  // namespace saccade::cli
