// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "yaml_fields.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace saccade::yaml {

namespace {

template <class Number>
std::string shortest(Number value) {
    std::array<char, 40> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
    return std::string(text.data(), end);
}

std::string position(const std::string& where, const YAML::Mark& mark) {
    if (mark.is_null()) return where;
    return where + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

}  // namespace

std::string format(float value) { return shortest(value); }
std::string format(double value) { return shortest(value); }
std::string format(int value) { return std::to_string(value); }

std::string format(const std::vector<int>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + format(values[i]);
    return text + "]";
}

std::string position(const std::string& where, const YAML::Node& node) { return position(where, node.Mark()); }

std::string describe(const YAML::Node& node) {
    if (node.IsScalar()) return "`" + node.Scalar() + "`";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a mapping";
    return "nothing";
}

std::string read_file(const std::filesystem::path& path, std::string_view what) {
    const std::string where = path.string();
    if (!std::filesystem::exists(path)) throw Error(where + ": no such " + std::string(what));
    if (!std::filesystem::is_regular_file(path)) throw Error(where + ": not a regular file");
    // Checked before the text is read into memory: a configuration or a task is a few KiB.
    constexpr std::uintmax_t max_bytes = 1 << 20;
    if (const std::uintmax_t bytes = std::filesystem::file_size(path); bytes > max_bytes)
        throw Error(where + ": the " + std::string(what) + " has " + std::to_string(bytes) + " bytes; at most " +
                    std::to_string(max_bytes) + " (1 MiB) are read");
    std::ifstream stream(path, std::ios::binary);
    if (!stream) throw Error(where + ": cannot open the file: " + std::strerror(errno));
    std::string text{std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
    if (stream.bad()) throw Error(where + ": cannot read the file: " + std::strerror(errno));
    return text;
}

YAML::Node parse(const std::string& text, const std::string& where) {
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw Error(position(where, e.mark) + ": malformed YAML: " + e.msg);
    }
}

void Value::expected(std::string_view what) const {
    throw Error(position(where, node) + ": " + key + ": expected " + std::string(what) + ", got " + describe(node));
}

void read(const Value& value, bool& out) {
    if (!value.node.IsScalar() || (value.node.Scalar() != "true" && value.node.Scalar() != "false")) value.expected("true or false");
    out = value.node.Scalar() == "true";
}

void read(const Value& value, int& out) {
    if (!value.node.IsScalar() || !YAML::convert<int>::decode(value.node, out)) value.expected("an integer");
}

void read(const Value& value, double& out) {
    if (!value.node.IsScalar() || !YAML::convert<double>::decode(value.node, out)) value.expected("a number");
}

// Read as double so that a value beyond float's range is reported as such, not as "not a number".
void read(const Value& value, float& out) {
    double number = 0;
    read(value, number);
    if (std::isfinite(number) && std::abs(number) > std::numeric_limits<float>::max())
        value.expected("a number within the range of a 32-bit float");
    out = static_cast<float>(number);
}

void read(const Value& value, std::string& out) {
    if (!value.node.IsScalar()) value.expected("a text");
    out = value.node.Scalar();
}

void read(const Value& value, std::vector<int>& out) {
    if (!value.node.IsSequence()) value.expected("a list of integers, such as [2, 3, 4]");
    out.clear();
    for (std::size_t i = 0; i < value.node.size(); ++i) {
        const std::string key = value.key + "[" + std::to_string(i) + "]";
        read(Value{value.node[i], key, value.where}, out.emplace_back());
    }
}

void expect_mapping(const YAML::Node& node, const std::string& key, const std::string& where) {
    if (!node.IsMap() && !node.IsNull())
        throw Error(position(where, node) + ": " + key + ": expected a mapping of keys, got " + describe(node));
}

std::string key_name(const YAML::Node& node, const std::string& where) {
    if (!node.IsScalar()) throw Error(position(where, node) + ": keys are plain names, got " + describe(node));
    return node.Scalar();
}

void mark_seen(std::set<std::string>& seen, const std::string& key, const YAML::Node& node, const std::string& where) {
    if (!seen.insert(key).second) throw Error(position(where, node) + ": " + key + " is given twice");
}

void unknown_key(const YAML::Node& key_node, const std::string& key, const std::string& owner, const std::string& known,
                 const std::string& where) {
    const std::string listing = owner == "the document" ? "the keys are " + known : owner + " has " + known;
    throw Error(position(where, key_node) + ": unknown key " + key + " (" + listing + ")");
}

}  // namespace saccade::yaml
