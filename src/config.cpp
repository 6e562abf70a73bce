// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The configuration loader: YAML text → Config, and the range check of every value.
// Errors name the source, the full key (`surprise.xi`) and what is allowed, so that a user can
// fix the file without reading this code.
#include "saccade/config.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <set>
#include <string_view>
#include <utility>

#include "saccade/error.hpp"
#include "yaml_fields.hpp"

namespace saccade {
namespace {

// 2^11 = 2048 pixels a side for the deepest level: beyond that no camera frame fits the pyramid.
constexpr int max_levels = 12;

constexpr std::array<std::pair<std::string_view, Model>, 2> model_names{{
    {"itti", Model::itti},
    {"goncalves", Model::goncalves},
}};
constexpr std::array<std::pair<std::string_view, Profile>, 4> profile_names{{
    {"monitor", Profile::monitor},
    {"search", Profile::search},
    {"reach", Profile::reach},
    {"avoid", Profile::avoid},
}};
constexpr std::array<std::pair<std::string_view, NormalizeMethod>, 2> method_names{{
    {"maxima", NormalizeMethod::maxima},
    {"iterative", NormalizeMethod::iterative},
}};
constexpr std::array<std::pair<std::string_view, SurpriseFormula>, 2> formula_names{{
    {"exact", SurpriseFormula::exact},
    {"as_printed", SurpriseFormula::as_printed},
}};
constexpr std::array<std::pair<std::string_view, SurpriseMemory>, 2> memory_names{{
    {"paper", SurpriseMemory::paper},
    {"accumulate", SurpriseMemory::accumulate},
}};

}  // namespace

// Found by argument-dependent lookup from yaml::field, so in the namespace of the enums.
void read(const yaml::Value& value, Model& out) { yaml::read_enum(value, model_names, out); }
void read(const yaml::Value& value, Profile& out) { yaml::read_enum(value, profile_names, out); }
void read(const yaml::Value& value, NormalizeMethod& out) { yaml::read_enum(value, method_names, out); }
void read(const yaml::Value& value, SurpriseFormula& out) { yaml::read_enum(value, formula_names, out); }
void read(const yaml::Value& value, SurpriseMemory& out) { yaml::read_enum(value, memory_names, out); }

namespace {

using yaml::format;
using Checker = yaml::RangeCheck;

// ---- validation ----

bool strictly_increasing(const std::vector<int>& values) {
    return std::ranges::adjacent_find(values, std::greater_equal<>()) == values.end();
}

bool distinct(std::vector<int> values) {
    std::ranges::sort(values);
    return std::ranges::adjacent_find(values) == values.end();
}

bool all_within(const std::vector<int>& values, int low, int high) {
    return std::ranges::all_of(values, [&](int v) { return low <= v && v <= high; });
}

// Each center and delta is bounded first, so that levels() below cannot overflow.
void validate_feature_maps(const Config& config, const Checker& check) {
    const FeatureMapsConfig& f = config.feature_maps;
    const int max_center = max_levels - 2;  // the smallest δ is 1
    check("feature_maps.centers", f.centers,
          !f.centers.empty() && all_within(f.centers, 0, max_center) && strictly_increasing(f.centers),
          "a non-empty, strictly increasing list of levels 0 ... " + format(max_center));
    check("feature_maps.deltas", f.deltas, !f.deltas.empty() && all_within(f.deltas, 1, max_levels - 1) && distinct(f.deltas),
          "a non-empty list of distinct integers 1 ... " + format(max_levels - 1));
    const int levels = config.levels();
    check("max(feature_maps.centers) + max(feature_maps.deltas) + 1", levels, levels <= max_levels,
          "at most " + format(max_levels) + " pyramid levels");
    // The across-scale sum resizes every center level to the map level: any pyramid level works.
    check("feature_maps.map_level", f.map_level, 0 <= f.map_level && f.map_level < levels,
          "0 <= map_level <= " + format(levels - 1) + " (the deepest pyramid level)");
}

void validate_gabor(const GaborConfig& g, const Checker& check) {
    check("gabor.orientations", g.orientations, 1 <= g.orientations && g.orientations <= 16, "1 <= orientations <= 16");
    // Odd, so that the kernel has a center pixel and the energy map is not shifted.
    check("gabor.size", g.size, 3 <= g.size && g.size <= 31 && g.size % 2 == 1, "an odd integer 3 ... 31");
    check("gabor.sigma", g.sigma, 0 < g.sigma && g.sigma <= static_cast<float>(g.size),
               "0 < sigma <= size (" + format(g.size) + ")");
    // A period under 2 pixels is above the Nyquist limit of the level.
    check("gabor.wavelength", g.wavelength, g.wavelength >= 2, "wavelength >= 2");
}

// The iterative N(·): a positive count, σ as fractions of the map (the inhibitory one the wider),
// non-negative strengths.
void validate_iterative(const NormalizeConfig& n, const Checker& check) {
    check("normalize.iterations", n.iterations, 1 <= n.iterations && n.iterations <= 100, "1 <= iterations <= 100");
    check("normalize.sigma_ex", n.sigma_ex, 0 < n.sigma_ex && n.sigma_ex <= 1, "0 < sigma_ex <= 1");
    check("normalize.sigma_inh", n.sigma_inh, n.sigma_ex < n.sigma_inh && n.sigma_inh <= 1,
          "sigma_ex (" + format(n.sigma_ex) + ") < sigma_inh <= 1");
    check("normalize.c_ex", n.c_ex, 0 <= n.c_ex && n.c_ex <= 10, "0 <= c_ex <= 10");
    check("normalize.c_inh", n.c_inh, 0 <= n.c_inh && n.c_inh <= 10, "0 <= c_inh <= 10");
    check("normalize.C_inh", n.C_inh, 0 <= n.C_inh && n.C_inh < 1, "0 <= C_inh < 1");
}

void validate_weights(const WeightsConfig& w, const Checker& check) {
    check("weights.intensity", w.intensity, w.intensity >= 0, "intensity >= 0");
    check("weights.color", w.color, w.color >= 0, "color >= 0");
    check("weights.orientation", w.orientation, w.orientation >= 0, "orientation >= 0");
    // S divides by the sum.
    const float sum = w.intensity + w.color + w.orientation;
    check("weights.intensity + weights.color + weights.orientation", sum, sum > 0, "a sum > 0");
}

// ξ before B: B may be derived from ξ, and then a bad ξ is the error to report.
void validate_surprise(const SurpriseConfig& s, const Checker& check) {
    check("surprise.A", s.A, s.A > 0, "A > 0");
    check("surprise.xi", s.xi, 0 < s.xi && s.xi < 1, "0 < xi < 1");
    check("surprise.B", s.B, s.B > 0, "B > 0");
}

// The fovea needs at least two cells a level for the difference of its windows' sizes to mean
// anything, and the derivative kernels must fit in a level (reflect-101 within the level).
void validate_goncalves(const GoncalvesConfig& g, const Checker& check) {
    check("goncalves.levels", g.levels, 1 <= g.levels && g.levels <= 8, "1 <= levels <= 8");
    check("goncalves.size", g.size, 2 <= g.size && g.size <= 64, "2 <= size <= 64");
    check("goncalves.sigma", g.sigma, 0.25f <= g.sigma && g.radius() <= g.size - 1,
          "0.25 <= sigma, ceil(4·sigma) <= size − 1 = " + format(g.size - 1) + " (the kernel fits in a level)");
    check("goncalves.disparity_range", g.disparity_range, 1 <= g.disparity_range && g.disparity_range <= g.size - 1,
          "1 <= disparity_range <= size − 1 = " + format(g.size - 1) + " (a shift within level 0)");
    check("goncalves.disparity_patch", g.disparity_patch, 0 <= g.disparity_patch && 2 * g.disparity_patch + 1 <= g.size,
          "0 <= disparity_patch, 2·disparity_patch + 1 <= size = " + format(g.size) + " (the patch fits in a level)");
    for (const Profile profile : all_profiles) {
        const TaskWeights& w = g.profiles[profile];
        const std::string prefix = "goncalves.profiles." + to_string(profile) + ".";
        for (const auto& [name, member] : task_weight_names)
            check(prefix + std::string(name), w.*member, w.*member >= 0, "a weight >= 0");
    }
}

void validate_at(const Config& config, const std::string& where) {
    const Checker check{where};
    validate_goncalves(config.goncalves, check);
    const float threshold = config.channels.intensity_threshold;
    check("channels.intensity_threshold", threshold, 0 <= threshold && threshold < 1,
               "0 <= intensity_threshold < 1");
    validate_feature_maps(config, check);
    validate_gabor(config.gabor, check);
    check("normalize.ceiling", config.normalize.ceiling, config.normalize.ceiling > 0, "ceiling > 0");
    const float local_max = config.normalize.local_max_threshold;
    check("normalize.local_max_threshold", local_max, 0 <= local_max && local_max < 1,
               "0 <= local_max_threshold < 1");
    const float flat = config.normalize.flat_range;
    check("normalize.flat_range", flat, 0 <= flat && flat < 1, "0 <= flat_range < 1");
    validate_iterative(config.normalize, check);
    check("saliency.blur", config.saliency.blur, 0 <= config.saliency.blur && config.saliency.blur <= 1, "0 <= blur <= 1");
    validate_weights(config.weights, check);
    validate_surprise(config.surprise, check);
    const float radius = config.fixations.ior_radius;
    check("fixations.ior_radius", radius, 0 < radius && radius <= 1, "0 < ior_radius <= 1");
}

// ---- parsing ----


template <class Part, class Access>
yaml::Field<Part> field(std::string_view name, Access access) {
    return yaml::field<Part>(name, access);
}

std::vector<yaml::Field<TaskWeights>> weight_fields() {
    std::vector<yaml::Field<TaskWeights>> fields;
    for (const auto& weight : task_weight_names)  // not a structured binding: Clang 14 cannot capture one
        fields.push_back(field<TaskWeights>(weight.first, [member = weight.second](TaskWeights& w) -> float& { return w.*member; }));
    return fields;
}

yaml::Field<GoncalvesConfig> profiles_section() {
    using yaml::section;
    std::vector<yaml::Field<Profiles>> profiles;
    for (const auto& [name, profile] : profile_names)  // names with static storage: Field keeps a string_view
        // (An init-capture: Clang before 16 cannot capture a structured binding.)
        profiles.push_back(section<Profiles, TaskWeights>(name, weight_fields(), [p = profile](Profiles& t) -> auto& { return t[p]; }));
    return section<GoncalvesConfig, Profiles>("profiles", std::move(profiles), [](GoncalvesConfig& g) -> auto& { return g.profiles; });
}

// The key tree of the file, in the order of the struct tree.
const std::vector<yaml::Field<Config>>& sections() {
    using yaml::section;
    static const std::vector<yaml::Field<Config>> table{
        field<Config>("model", [](Config& c) -> auto& { return c.model; }),
        section<Config, GoncalvesConfig>("goncalves",
                                         {field<GoncalvesConfig>("levels", [](auto& g) -> auto& { return g.levels; }),
                                          field<GoncalvesConfig>("size", [](auto& g) -> auto& { return g.size; }),
                                          field<GoncalvesConfig>("sigma", [](auto& g) -> auto& { return g.sigma; }),
                                          field<GoncalvesConfig>("disparity_range", [](auto& g) -> auto& { return g.disparity_range; }),
                                          field<GoncalvesConfig>("disparity_patch", [](auto& g) -> auto& { return g.disparity_patch; }),
                                          field<GoncalvesConfig>("profile", [](auto& g) -> auto& { return g.profile; }), profiles_section()},
                                         [](Config& c) -> auto& { return c.goncalves; }),
        section<Config, ChannelsConfig>("channels", {field<ChannelsConfig>("intensity_threshold", [](auto& c) -> auto& { return c.intensity_threshold; })},
                                        [](Config& c) -> auto& { return c.channels; }),
        section<Config, FeatureMapsConfig>("feature_maps",
                                           {field<FeatureMapsConfig>("centers", [](auto& c) -> auto& { return c.centers; }),
                                            field<FeatureMapsConfig>("deltas", [](auto& c) -> auto& { return c.deltas; }),
                                            field<FeatureMapsConfig>("map_level", [](auto& c) -> auto& { return c.map_level; }),
                                            field<FeatureMapsConfig>("adapt", [](auto& c) -> auto& { return c.adapt; })},
                                           [](Config& c) -> auto& { return c.feature_maps; }),
        section<Config, GaborConfig>("gabor",
                                     {field<GaborConfig>("orientations", [](auto& c) -> auto& { return c.orientations; }),
                                      field<GaborConfig>("size", [](auto& c) -> auto& { return c.size; }),
                                      field<GaborConfig>("sigma", [](auto& c) -> auto& { return c.sigma; }),
                                      field<GaborConfig>("wavelength", [](auto& c) -> auto& { return c.wavelength; })},
                                     [](Config& c) -> auto& { return c.gabor; }),
        section<Config, NormalizeConfig>("normalize",
                                         {field<NormalizeConfig>("method", [](auto& c) -> auto& { return c.method; }),
                                          field<NormalizeConfig>("ceiling", [](auto& c) -> auto& { return c.ceiling; }),
                                          field<NormalizeConfig>("local_max_threshold", [](auto& c) -> auto& { return c.local_max_threshold; }),
                                          field<NormalizeConfig>("flat_range", [](auto& c) -> auto& { return c.flat_range; }),
                                          field<NormalizeConfig>("iterations", [](auto& c) -> auto& { return c.iterations; }),
                                          field<NormalizeConfig>("sigma_ex", [](auto& c) -> auto& { return c.sigma_ex; }),
                                          field<NormalizeConfig>("sigma_inh", [](auto& c) -> auto& { return c.sigma_inh; }),
                                          field<NormalizeConfig>("c_ex", [](auto& c) -> auto& { return c.c_ex; }),
                                          field<NormalizeConfig>("c_inh", [](auto& c) -> auto& { return c.c_inh; }),
                                          field<NormalizeConfig>("C_inh", [](auto& c) -> auto& { return c.C_inh; })},
                                         [](Config& c) -> auto& { return c.normalize; }),
        section<Config, SaliencyConfig>("saliency", {field<SaliencyConfig>("blur", [](auto& c) -> auto& { return c.blur; })},
                                        [](Config& c) -> auto& { return c.saliency; }),
        section<Config, WeightsConfig>("weights",
                                       {field<WeightsConfig>("intensity", [](auto& c) -> auto& { return c.intensity; }),
                                        field<WeightsConfig>("color", [](auto& c) -> auto& { return c.color; }),
                                        field<WeightsConfig>("orientation", [](auto& c) -> auto& { return c.orientation; })},
                                       [](Config& c) -> auto& { return c.weights; }),
        section<Config, SurpriseConfig>("surprise",
                                        {field<SurpriseConfig>("A", [](auto& c) -> auto& { return c.A; }),
                                         field<SurpriseConfig>("B", [](auto& c) -> auto& { return c.B; }),
                                         field<SurpriseConfig>("xi", [](auto& c) -> auto& { return c.xi; }),
                                         field<SurpriseConfig>("formula", [](auto& c) -> auto& { return c.formula; }),
                                         field<SurpriseConfig>("memory", [](auto& c) -> auto& { return c.memory; })},
                                        [](Config& c) -> auto& { return c.surprise; }),
        section<Config, FixationsConfig>("fixations", {field<FixationsConfig>("ior_radius", [](auto& c) -> auto& { return c.ior_radius; })},
                                         [](Config& c) -> auto& { return c.fixations; }),
    };
    return table;
}

Config read_document(const YAML::Node& root, const std::string& where) {
    Config config;
    std::set<std::string> seen;
    yaml::read_mapping(root, "", sections(), where, seen, config);
    // Scales the file names are the scales it wants, unless it asks for adapt itself.
    const bool names_scales = seen.contains("feature_maps.centers") || seen.contains("feature_maps.deltas") ||
                              seen.contains("feature_maps.map_level");
    if (names_scales && !seen.contains("feature_maps.adapt")) config.feature_maps.adapt = false;
    // Keep B at the fixed point 1/(1−ξ) of β ← ξβ + 1 for the ξ the file chose.
    if (seen.contains("surprise.xi") && !seen.contains("surprise.B"))
        config.surprise.B = 1.0f / (1.0f - config.surprise.xi);
    return config;
}

}  // namespace

int Config::levels() const {
    if (feature_maps.centers.empty() || feature_maps.deltas.empty())
        throw Error("config: feature_maps.centers and feature_maps.deltas must not be empty");
    return std::ranges::max(feature_maps.centers) + std::ranges::max(feature_maps.deltas) + 1;
}

namespace {

// How many octaves lower feature_maps.adapt may take the scales: every centre and the map level
// stay ≥ 0.
int most_octaves_down(const FeatureMapsConfig& f) {
    return f.adapt ? std::min(std::ranges::min(f.centers), f.map_level) : 0;
}

std::string join(const std::vector<int>& values) { return yaml::format(values); }

}  // namespace

int Config::min_frame_side() const {
    if (model == Model::goncalves) return goncalves.size;
    return 1 << (levels() - 1 - most_octaves_down(feature_maps));
}

Config Config::for_frame(int width, int height) const {
    const int side = std::min(width, height);
    if (model == Model::goncalves || side >= 1 << (levels() - 1)) {
        Config fitted = *this;
        fitted.feature_maps.adapt = false;
        return fitted;
    }
    const FeatureMapsConfig& f = feature_maps;
    const std::string frame = std::to_string(width) + "×" + std::to_string(height);
    if (!f.adapt)
        throw Error("frame " + frame + " is smaller than the " + std::to_string(1 << (levels() - 1)) +
                    " pixels a side that feature_maps.centers " + join(f.centers) + " and deltas " + join(f.deltas) +
                    " need (pyramid levels 0…" + std::to_string(levels() - 1) +
                    "): lower them, or set feature_maps.adapt: true to take them an octave lower for each halving of the frame");
    if (side < min_frame_side())
        throw Error("frame " + frame + " is smaller than the " + std::to_string(min_frame_side()) +
                    " pixels a side that the lowest octave of feature_maps.centers " + join(f.centers) + " and deltas " +
                    join(f.deltas) + " needs: a frame needs at least " + std::to_string(min_frame_side()) +
                    " pixels a side, or lower feature_maps.deltas");
    int octaves = 0;
    while (side < 1 << (levels() - 1 - octaves)) ++octaves;
    Config fitted = *this;
    for (int& c : fitted.feature_maps.centers) c -= octaves;
    fitted.feature_maps.map_level -= octaves;
    fitted.feature_maps.adapt = false;
    return fitted;
}

int GoncalvesConfig::radius() const { return static_cast<int>(std::ceil(4.0f * sigma)); }

const TaskWeights& Profiles::operator[](Profile profile) const {
    switch (profile) {
        case Profile::monitor: return monitor;
        case Profile::search: return search;
        case Profile::reach: return reach;
        case Profile::avoid: return avoid;
    }
    throw Error("unknown profile");
}

TaskWeights& Profiles::operator[](Profile profile) { return const_cast<TaskWeights&>(std::as_const(*this)[profile]); }

void validate(const Config& config) { validate_at(config, "config"); }

Config parse_config(const std::string& text, const std::string& where) {
    const Config config = read_document(yaml::parse(text, where), where);
    validate_at(config, where);
    return config;
}

Config load_config(const std::filesystem::path& path) {
    return parse_config(yaml::read_file(path, "configuration file"), path.string());
}

WeightsConfig itti_weights(const TaskWeights& task, const WeightsConfig& base) {
    return {.intensity = task.I0, .color = base.color, .orientation = 0.5f * (task.I1 + task.I2)};
}

std::string to_string(Model model) { return yaml::name_of(model_names, model); }
std::string to_string(Profile profile) { return yaml::name_of(profile_names, profile); }

Profile parse_profile(const std::string& name) {
    for (const auto& [text, profile] : profile_names)
        if (text == name) return profile;
    throw Error("unknown task profile '" + name + "': monitor, search, reach or avoid expected");
}

std::string to_string(NormalizeMethod method) { return yaml::name_of(method_names, method); }
std::string to_string(SurpriseFormula formula) { return yaml::name_of(formula_names, formula); }
std::string to_string(SurpriseMemory memory) { return yaml::name_of(memory_names, memory); }

}  // namespace saccade
