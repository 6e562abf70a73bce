// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading YAML into plain structs with errors that name the source, the full key and what is
// expected (`task.yaml:4:12: targets[0].id: expected an integer, got `x``), and the range check
// with the one message shape `where: key = value is out of range: allowed …`. Shared by the
// library's configuration and the host's task files.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "saccade/error.hpp"

namespace saccade::yaml {

// Shortest text that reads back as the same number, so that 0.1f prints as 0.1.
std::string format(float value);
std::string format(double value);
std::string format(int value);
std::string format(const std::vector<int>& values);

// Throws the range error when `ok` is false; NaN and ±inf are always out of range.
struct RangeCheck {
    const std::string& where;

    template <class T>
    void operator()(std::string_view key, const T& value, bool ok, std::string_view allowed) const {
        if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
        if (!ok)
            throw Error(where + ": " + std::string(key) + " = " + format(value) + " is out of range: allowed " +
                        std::string(allowed));
    }
};

// `where:line:column` (1-based), the way compilers point into a file.
std::string position(const std::string& where, const YAML::Node& node);
std::string describe(const YAML::Node& node);

// The text of a file, or an Error naming it (missing, not a file, unreadable).
std::string read_file(const std::filesystem::path& path, std::string_view what);
// Parses YAML text; a syntax error names where:line:column.
YAML::Node parse(const std::string& text, const std::string& where);

// One value in the file: the node, its full key and the source, for messages.
struct Value {
    const YAML::Node& node;
    const std::string& key;
    const std::string& where;
    std::set<std::string>* seen = nullptr;  // the full keys read so far, for nested mappings
    [[noreturn]] void expected(std::string_view what) const;
};

void read(const Value& value, bool& out);  // true or false
void read(const Value& value, int& out);
void read(const Value& value, float& out);   // a number within float's range
void read(const Value& value, double& out);
void read(const Value& value, std::string& out);
void read(const Value& value, std::vector<int>& out);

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

template <class Enum, std::size_t n>
std::string name_of(const std::array<std::pair<std::string_view, Enum>, n>& names, Enum value) {
    for (const auto& [name, e] : names)
        if (e == value) return std::string(name);
    return "unknown";
}

// A key of a mapping and how to read it into the struct T.
template <class T>
struct Field {
    std::string_view name;
    std::function<void(const Value&, T&)> read;
};

// `access` returns a reference to the field; the overload of read() for its type parses it.
template <class T, class Access>
Field<T> field(std::string_view name, Access access) {
    return {name, [access](const Value& value, T& target) { read(value, access(target)); }};
}

// A null node is an empty mapping: a section whose keys are all commented out keeps its defaults.
void expect_mapping(const YAML::Node& node, const std::string& key, const std::string& where);
std::string key_name(const YAML::Node& node, const std::string& where);
// Records a full key; a key given twice is an error rather than a silent choice of one of them.
void mark_seen(std::set<std::string>& seen, const std::string& key, const YAML::Node& node, const std::string& where);
[[noreturn]] void unknown_key(const YAML::Node& key_node, const std::string& key, const std::string& owner,
                              const std::string& known, const std::string& where);

template <class T>
std::string names_of(const std::vector<Field<T>>& fields) {
    std::string names;
    for (const auto& f : fields) names += (names.empty() ? "" : ", ") + std::string(f.name);
    return names;
}

// Reads the mapping `node` (keys `prefix` + name) field by field into `target`; unknown and
// repeated keys are errors.
template <class T>
void read_mapping(const YAML::Node& node, const std::string& prefix, const std::vector<Field<T>>& fields,
                  const std::string& where, std::set<std::string>& seen, T& target) {
    const std::string owner = prefix.empty() ? "the document" : prefix.substr(0, prefix.size() - 1);
    expect_mapping(node, owner, where);
    if (node.IsNull()) return;
    for (const auto& item : node) {
        const std::string name = key_name(item.first, where);
        const std::string key = prefix + name;
        const auto it = std::find_if(fields.begin(), fields.end(), [&](const Field<T>& f) { return f.name == name; });
        if (it == fields.end()) unknown_key(item.first, key, owner, names_of(fields), where);
        mark_seen(seen, key, item.first, where);
        it->read(Value{item.second, key, where, &seen}, target);
    }
}

// A key whose value is a nested mapping read with `fields` into the part of T that `access` returns.
template <class T, class Part, class Access>
Field<T> section(std::string_view name, std::vector<Field<Part>> fields, Access access) {
    return {name, [fields = std::move(fields), access](const Value& value, T& target) {
                read_mapping(value.node, value.key + ".", fields, value.where, *value.seen, access(target));
            }};
}

}  // namespace saccade::yaml
