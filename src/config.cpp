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

#include <yaml-cpp/yaml.h>

#include "saccade/error.hpp"

namespace saccade {
namespace {

// 2^11 = 2048 pixels a side for the deepest level: beyond that no camera frame fits the pyramid.
constexpr int max_levels = 12;

constexpr std::array<std::pair<std::string_view, SurpriseFormula>, 2> formula_names{{
    {"exact", SurpriseFormula::exact},
    {"as_printed", SurpriseFormula::as_printed},
}};
constexpr std::array<std::pair<std::string_view, SurpriseMemory>, 2> memory_names{{
    {"paper", SurpriseMemory::paper},
    {"accumulate", SurpriseMemory::accumulate},
}};

// ---- formatting values for messages ----

// Shortest text that reads back as the same float, so that 0.1f prints as 0.1, not 0.100000001.
std::string format(float value) {
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
    return std::string(text.data(), end);
}

std::string format(int value) { return std::to_string(value); }

std::string format(const std::vector<int>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + format(values[i]);
    return text + "]";
}

// ---- validation ----

// Throws the one message shape of a range error: `where: key = value is out of range: allowed …`.
struct Checker {
    const std::string& where;

    void operator()(bool ok, std::string_view key, const std::string& value, const std::string& allowed) const {
        if (!ok)
            throw Error(where + ": " + std::string(key) + " = " + value + " is out of range: allowed " + allowed);
    }
    // NaN fails every comparison, but inf passes one-sided bounds: test finiteness explicitly.
    void real(std::string_view key, float value, bool ok, const std::string& allowed) const {
        (*this)(std::isfinite(value) && ok, key, format(value), allowed);
    }
};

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
    check(!f.centers.empty() && all_within(f.centers, 0, max_center) && strictly_increasing(f.centers),
          "feature_maps.centers", format(f.centers),
          "a non-empty, strictly increasing list of levels 0 ... " + format(max_center));
    check(!f.deltas.empty() && all_within(f.deltas, 1, max_levels - 1) && distinct(f.deltas), "feature_maps.deltas",
          format(f.deltas), "a non-empty list of distinct integers 1 ... " + format(max_levels - 1));
    const int levels = config.levels();
    check(levels <= max_levels, "max(feature_maps.centers) + max(feature_maps.deltas) + 1", format(levels),
          "at most " + format(max_levels) + " pyramid levels");
    // The across-scale sum resizes every center level to the map level: any pyramid level works.
    check(0 <= f.map_level && f.map_level < levels, "feature_maps.map_level", format(f.map_level),
          "0 <= map_level <= " + format(levels - 1) + " (the deepest pyramid level)");
}

void validate_gabor(const GaborConfig& g, const Checker& check) {
    check(1 <= g.orientations && g.orientations <= 16, "gabor.orientations", format(g.orientations),
          "1 <= orientations <= 16");
    // Odd, so that the kernel has a center pixel and the energy map is not shifted.
    check(3 <= g.size && g.size <= 31 && g.size % 2 == 1, "gabor.size", format(g.size), "an odd integer 3 ... 31");
    check.real("gabor.sigma", g.sigma, 0 < g.sigma && g.sigma <= static_cast<float>(g.size),
               "0 < sigma <= size (" + format(g.size) + ")");
    // A period under 2 pixels is above the Nyquist limit of the level.
    check.real("gabor.wavelength", g.wavelength, g.wavelength >= 2, "wavelength >= 2");
}

void validate_weights(const WeightsConfig& w, const Checker& check) {
    check.real("weights.intensity", w.intensity, w.intensity >= 0, "intensity >= 0");
    check.real("weights.color", w.color, w.color >= 0, "color >= 0");
    check.real("weights.orientation", w.orientation, w.orientation >= 0, "orientation >= 0");
    // S divides by the sum.
    const float sum = w.intensity + w.color + w.orientation;
    check.real("weights.intensity + weights.color + weights.orientation", sum, sum > 0, "a sum > 0");
}

// ξ before B: B may be derived from ξ, and then a bad ξ is the error to report.
void validate_surprise(const SurpriseConfig& s, const Checker& check) {
    check.real("surprise.A", s.A, s.A > 0, "A > 0");
    check.real("surprise.xi", s.xi, 0 < s.xi && s.xi < 1, "0 < xi < 1");
    check.real("surprise.B", s.B, s.B > 0, "B > 0");
}

void validate_at(const Config& config, const std::string& where) {
    const Checker check{where};
    const float threshold = config.channels.intensity_threshold;
    check.real("channels.intensity_threshold", threshold, 0 <= threshold && threshold < 1,
               "0 <= intensity_threshold < 1");
    validate_feature_maps(config, check);
    validate_gabor(config.gabor, check);
    check.real("normalize.M", config.normalize.M, config.normalize.M > 0, "M > 0");
    const float local_max = config.normalize.local_max_threshold;
    check.real("normalize.local_max_threshold", local_max, 0 <= local_max && local_max < 1,
               "0 <= local_max_threshold < 1");
    const float flat = config.normalize.flat_range;
    check.real("normalize.flat_range", flat, 0 <= flat && flat < 1, "0 <= flat_range < 1");
    validate_weights(config.weights, check);
    validate_surprise(config.surprise, check);
    const float radius = config.fixations.ior_radius;
    check.real("fixations.ior_radius", radius, 0 < radius && radius <= 1, "0 < ior_radius <= 1");
}

// ---- parsing ----

// `where:line:column` (1-based), the way compilers point into a file.
std::string position(const std::string& where, const YAML::Mark& mark) {
    if (mark.is_null()) return where;
    return where + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

std::string position(const std::string& where, const YAML::Node& node) { return position(where, node.Mark()); }

std::string describe(const YAML::Node& node) {
    if (node.IsScalar()) return "`" + node.Scalar() + "`";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a mapping";
    return "nothing";
}

// One value in the file: the node, its full key and the source, for messages.
struct Value {
    const YAML::Node& node;
    const std::string& key;
    const std::string& where;

    [[noreturn]] void expected(std::string_view what) const {
        throw Error(position(where, node) + ": " + key + ": expected " + std::string(what) + ", got " + describe(node));
    }
};

void read(const Value& value, int& out) {
    if (!value.node.IsScalar() || !YAML::convert<int>::decode(value.node, out)) value.expected("an integer");
}

// Read as double so that a value beyond float's range is reported as such, not as "not a number".
void read(const Value& value, float& out) {
    double number = 0;
    if (!value.node.IsScalar() || !YAML::convert<double>::decode(value.node, number)) value.expected("a number");
    if (std::isfinite(number) && std::abs(number) > std::numeric_limits<float>::max())
        value.expected("a number within the range of a 32-bit float");
    out = static_cast<float>(number);
}

void read(const Value& value, std::vector<int>& out) {
    if (!value.node.IsSequence()) value.expected("a list of integers, such as [2, 3, 4]");
    out.clear();
    for (std::size_t i = 0; i < value.node.size(); ++i) {
        const std::string key = value.key + "[" + std::to_string(i) + "]";
        read(Value{value.node[i], key, value.where}, out.emplace_back());
    }
}

template <class Enum, std::size_t n>
void read_enum(const Value& value, const std::array<std::pair<std::string_view, Enum>, n>& names, Enum& out) {
    std::string choices;
    for (const auto& [name, e] : names) {
        if (value.node.IsScalar() && value.node.Scalar() == name) {
            out = e;
            return;
        }
        choices += (choices.empty() ? "" : " or ") + std::string(name);
    }
    value.expected(choices);
}

void read(const Value& value, SurpriseFormula& out) { read_enum(value, formula_names, out); }
void read(const Value& value, SurpriseMemory& out) { read_enum(value, memory_names, out); }

struct Field {
    std::string_view name;
    std::function<void(const Value&, Config&)> read;
};

// `access` returns a reference to the field; the overload of read() for its type parses it.
template <class Access>
Field field(std::string_view name, Access access) {
    return {name, [access](const Value& value, Config& config) { read(value, access(config)); }};
}

struct Section {
    std::string_view name;
    std::vector<Field> fields;
};

// The key tree of the file, in the order of the struct tree.
const std::vector<Section>& sections() {
    static const std::vector<Section> table{
        {"channels", {field("intensity_threshold", [](Config& c) -> auto& { return c.channels.intensity_threshold; })}},
        {"feature_maps",
         {field("centers", [](Config& c) -> auto& { return c.feature_maps.centers; }),
          field("deltas", [](Config& c) -> auto& { return c.feature_maps.deltas; }),
          field("map_level", [](Config& c) -> auto& { return c.feature_maps.map_level; })}},
        {"gabor",
         {field("orientations", [](Config& c) -> auto& { return c.gabor.orientations; }),
          field("size", [](Config& c) -> auto& { return c.gabor.size; }),
          field("sigma", [](Config& c) -> auto& { return c.gabor.sigma; }),
          field("wavelength", [](Config& c) -> auto& { return c.gabor.wavelength; })}},
        {"normalize",
         {field("M", [](Config& c) -> auto& { return c.normalize.M; }),
          field("local_max_threshold", [](Config& c) -> auto& { return c.normalize.local_max_threshold; }),
          field("flat_range", [](Config& c) -> auto& { return c.normalize.flat_range; })}},
        {"weights",
         {field("intensity", [](Config& c) -> auto& { return c.weights.intensity; }),
          field("color", [](Config& c) -> auto& { return c.weights.color; }),
          field("orientation", [](Config& c) -> auto& { return c.weights.orientation; })}},
        {"surprise",
         {field("A", [](Config& c) -> auto& { return c.surprise.A; }),
          field("B", [](Config& c) -> auto& { return c.surprise.B; }),
          field("xi", [](Config& c) -> auto& { return c.surprise.xi; }),
          field("formula", [](Config& c) -> auto& { return c.surprise.formula; }),
          field("memory", [](Config& c) -> auto& { return c.surprise.memory; })}},
        {"fixations", {field("ior_radius", [](Config& c) -> auto& { return c.fixations.ior_radius; })}},
    };
    return table;
}

template <class Entry>
const Entry* find_named(const std::vector<Entry>& entries, const std::string& name) {
    const auto it = std::ranges::find(entries, name, &Entry::name);
    return it == entries.end() ? nullptr : &*it;
}

template <class Entry>
std::string names_of(const std::vector<Entry>& entries) {
    std::string names;
    for (const Entry& entry : entries) names += (names.empty() ? "" : ", ") + std::string(entry.name);
    return names;
}

// A null node is an empty mapping: a section whose keys are all commented out keeps its defaults.
void expect_mapping(const YAML::Node& node, const std::string& key, const std::string& where) {
    if (!node.IsMap() && !node.IsNull())
        throw Error(position(where, node) + ": " + key + ": expected a mapping of keys, got " + describe(node));
}

std::string key_name(const YAML::Node& node, const std::string& where) {
    if (!node.IsScalar()) throw Error(position(where, node) + ": keys are plain names, got " + describe(node));
    return node.Scalar();
}

// Records a full key; a key given twice is an error rather than a silent choice of one of them.
void mark_seen(std::set<std::string>& seen, const std::string& key, const YAML::Node& node, const std::string& where) {
    if (!seen.insert(key).second) throw Error(position(where, node) + ": " + key + " is given twice");
}

void read_section(const Section& section, const YAML::Node& node, const std::string& where,
                  std::set<std::string>& seen, Config& config) {
    expect_mapping(node, std::string(section.name), where);
    if (node.IsNull()) return;
    const std::string prefix = std::string(section.name) + ".";
    for (const auto& item : node) {
        const std::string name = key_name(item.first, where);
        const std::string key = prefix + name;
        const Field* field = find_named(section.fields, name);
        if (!field)
            throw Error(position(where, item.first) + ": unknown key " + key + " (" + std::string(section.name) +
                        " has " + names_of(section.fields) + ")");
        mark_seen(seen, key, item.first, where);
        field->read(Value{item.second, key, where}, config);
    }
}

Config read_document(const YAML::Node& root, const std::string& where) {
    Config config;
    expect_mapping(root, "the document", where);
    if (root.IsNull()) return config;  // an empty file: all defaults
    std::set<std::string> seen;
    for (const auto& entry : root) {
        const std::string name = key_name(entry.first, where);
        const Section* section = find_named(sections(), name);
        if (!section)
            throw Error(position(where, entry.first) + ": unknown key " + name + " (the sections are " +
                        names_of(sections()) + ")");
        mark_seen(seen, name, entry.first, where);
        read_section(*section, entry.second, where, seen, config);
    }
    // Keep B at the fixed point 1/(1−ξ) of β ← ξβ + 1 for the ξ the file chose.
    if (seen.contains("surprise.xi") && !seen.contains("surprise.B"))
        config.surprise.B = 1.0f / (1.0f - config.surprise.xi);
    return config;
}

template <class Enum, std::size_t n>
std::string name_of(const std::array<std::pair<std::string_view, Enum>, n>& names, Enum value) {
    const auto it = std::ranges::find(names, value, &std::pair<std::string_view, Enum>::second);
    return it == names.end() ? "unknown" : std::string(it->first);
}

}  // namespace

int Config::levels() const {
    if (feature_maps.centers.empty() || feature_maps.deltas.empty())
        throw Error("config: feature_maps.centers and feature_maps.deltas must not be empty");
    return std::ranges::max(feature_maps.centers) + std::ranges::max(feature_maps.deltas) + 1;
}

int Config::min_frame_side() const { return 1 << (levels() - 1); }

void validate(const Config& config) { validate_at(config, "config"); }

Config parse_config(const std::string& yaml, const std::string& where) {
    YAML::Node root;
    try {
        root = YAML::Load(yaml);
    } catch (const YAML::Exception& e) {
        throw Error(position(where, e.mark) + ": malformed YAML: " + e.msg);
    }
    const Config config = read_document(root, where);
    validate_at(config, where);
    return config;
}

Config load_config(const std::filesystem::path& path) {
    const std::string where = path.string();
    if (!std::filesystem::exists(path)) throw Error(where + ": no such configuration file");
    if (!std::filesystem::is_regular_file(path)) throw Error(where + ": not a regular file");
    std::ifstream stream(path, std::ios::binary);
    if (!stream) throw Error(where + ": cannot open the file: " + std::strerror(errno));
    const std::string text{std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
    if (stream.bad()) throw Error(where + ": cannot read the file: " + std::strerror(errno));
    return parse_config(text, where);
}

std::string to_string(SurpriseFormula formula) { return name_of(formula_names, formula); }
std::string to_string(SurpriseMemory memory) { return name_of(memory_names, memory); }

}  // namespace saccade
