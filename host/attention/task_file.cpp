// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/task_file.hpp"

#include <set>

#include "saccade/attention/aruco_detector.hpp"
#include "saccade/attention/cascade_detector.hpp"
#include "saccade/error.hpp"
#include "yaml_fields.hpp"

namespace saccade {

constexpr std::array<std::pair<std::string_view, AttentionMap>, 2> attention_map_names{{
    {"surprise", AttentionMap::surprise},
    {"saliency", AttentionMap::saliency},
}};

// Found by argument-dependent lookup from yaml::field, so in the namespace of the enum.
void read(const yaml::Value& value, AttentionMap& out) { yaml::read_enum(value, attention_map_names, out); }

namespace {

using yaml::field;
using yaml::Field;
using yaml::section;

std::vector<Field<KalmanConfig>> kalman_fields() {
    return {field<KalmanConfig>("acceleration_sigma", [](auto& k) -> auto& { return k.acceleration_sigma; }),
            field<KalmanConfig>("measurement_sigma", [](auto& k) -> auto& { return k.measurement_sigma; }),
            field<KalmanConfig>("initial_position_sigma", [](auto& k) -> auto& { return k.initial_position_sigma; }),
            field<KalmanConfig>("initial_velocity_sigma", [](auto& k) -> auto& { return k.initial_velocity_sigma; })};
}

std::vector<Field<TargetSpec>> target_fields() {
    return {field<TargetSpec>("name", [](auto& t) -> auto& { return t.name; }),
            field<TargetSpec>("detector", [](auto& t) -> auto& { return t.detector; }),
            field<TargetSpec>("identity", [](auto& t) -> auto& { return t.identity; }),
            field<TargetSpec>("cascade", [](auto& t) -> auto& { return t.cascade; }),
            field<TargetSpec>("scale_factor", [](auto& t) -> auto& { return t.scale_factor; }),
            field<TargetSpec>("min_neighbors", [](auto& t) -> auto& { return t.min_neighbors; }),
            field<TargetSpec>("min_size", [](auto& t) -> auto& { return t.min_size; }),
            field<TargetSpec>("dictionary", [](auto& t) -> auto& { return t.dictionary; }),
            field<TargetSpec>("marker_length", [](auto& t) -> auto& { return t.marker_length; }),
            field<TargetSpec>("corner_sigma", [](auto& t) -> auto& { return t.corner_sigma; })};
}

// targets: a list of mappings, keys `targets[i].name` …
Field<TaskFile> targets_field() {
    return {"targets", [](const yaml::Value& value, TaskFile& task) {
                if (!value.node.IsSequence()) value.expected("a list of targets");
                for (std::size_t i = 0; i < value.node.size(); ++i)
                    yaml::read_mapping(value.node[i], "targets[" + std::to_string(i) + "].", target_fields(), value.where,
                                       *value.seen, task.targets.emplace_back());
            }};
}

Field<TaskFile> camera_field() {
    const std::vector<Field<PinholeCamera>> keys{field<PinholeCamera>("fx", [](auto& c) -> auto& { return c.fx; }),
                                                 field<PinholeCamera>("fy", [](auto& c) -> auto& { return c.fy; }),
                                                 field<PinholeCamera>("cx", [](auto& c) -> auto& { return c.cx; }),
                                                 field<PinholeCamera>("cy", [](auto& c) -> auto& { return c.cy; })};
    return {"camera", [keys](const yaml::Value& value, TaskFile& task) {
                yaml::read_mapping(value.node, "camera.", keys, value.where, *value.seen, task.camera.emplace());
            }};
}

Field<TaskFile> world_marker_field() {
    const std::vector<Field<WorldMarkerConfig>> keys{
        field<WorldMarkerConfig>("id", [](auto& w) -> auto& { return w.id; }),
        field<WorldMarkerConfig>("dictionary", [](auto& w) -> auto& { return w.dictionary; }),
        field<WorldMarkerConfig>("marker_length", [](auto& w) -> auto& { return w.marker_length; }),
        field<WorldMarkerConfig>("still_pixels", [](auto& w) -> auto& { return w.still_pixels; })};
    return {"world_marker", [keys](const yaml::Value& value, TaskFile& task) {
                yaml::read_mapping(value.node, "world_marker.", keys, value.where, *value.seen, task.world_marker.emplace());
            }};
}

const std::vector<Field<TaskFile>>& task_fields() {
    static const std::vector<Field<TaskFile>> table{
        targets_field(),
        field<TaskFile>("operation_frames", [](auto& t) -> auto& { return t.operation_frames; }),
        camera_field(),
        world_marker_field(),
        section<TaskFile, SwitchingConfig>("switching",
                                           {field<SwitchingConfig>("L", [](auto& s) -> auto& { return s.L; }),
                                            field<SwitchingConfig>("uncertainty_threshold",
                                                                   [](auto& s) -> auto& { return s.uncertainty_threshold; })},
                                           [](TaskFile& t) -> auto& { return t.host.switching; }),
        section<TaskFile, FoaConfig>("foa",
                                     {field<FoaConfig>("map", [](auto& f) -> auto& { return f.map; }),
                                      field<FoaConfig>("surprise_floor", [](auto& f) -> auto& { return f.surprise_floor; }),
                                      field<FoaConfig>("fraction", [](auto& f) -> auto& { return f.fraction; }),
                                      field<FoaConfig>("margin", [](auto& f) -> auto& { return f.margin; }),
                                      field<FoaConfig>("min_side", [](auto& f) -> auto& { return f.min_side; }),
                                      field<FoaConfig>("max_side", [](auto& f) -> auto& { return f.max_side; }),
                                      field<FoaConfig>("ior_decay", [](auto& f) -> auto& { return f.ior_decay; })},
                                     [](TaskFile& t) -> auto& { return t.host.foa; }),
        section<TaskFile, TrackingConfig>(
            "tracking",
            {section<TrackingConfig, KalmanConfig>("image", kalman_fields(), [](TrackingConfig& t) -> auto& { return t.image; }),
             section<TrackingConfig, KalmanConfig>("space", kalman_fields(), [](TrackingConfig& t) -> auto& { return t.space; }),
             field<TrackingConfig>("orientation_sigma", [](auto& t) -> auto& { return t.orientation_sigma; }),
             field<TrackingConfig>("position_sigma", [](auto& t) -> auto& { return t.position_sigma; })},
            [](TaskFile& t) -> auto& { return t.host.tracking; }),
    };
    return table;
}

// Keys that belong to one kind of detector only.
const std::set<std::string> cascade_keys{"cascade", "scale_factor", "min_neighbors", "min_size"};
const std::set<std::string> aruco_keys{"dictionary", "marker_length", "corner_sigma"};

// The dictionary exists and holds marker `id`.
void check_marker(const std::string& dictionary, int id, const std::string& prefix, const std::string& id_key,
                  const std::string& where) {
    int count = 0;
    try {
        count = aruco_dictionary(dictionary)->bytesList.rows;
    } catch (const Error& e) {
        throw Error(where + ": " + prefix + "dictionary: " + e.what());
    }
    if (id >= count)
        throw Error(where + ": " + prefix + id_key + " = " + std::to_string(id) + " is out of range: " + dictionary +
                    " has the markers 0 … " + std::to_string(count - 1));
}

void validate_target(const TargetSpec& t, const std::string& prefix, const std::set<std::string>& seen,
                     const std::string& where) {
    if (t.name.empty()) throw Error(where + ": " + prefix + "name is missing: every target needs a name");
    if (t.detector != "cascade" && t.detector != "aruco")
        throw Error(where + ": " + prefix + "detector = '" + t.detector + "' is unknown: cascade or aruco expected");
    const auto& foreign = t.detector == "cascade" ? aruco_keys : cascade_keys;
    for (const std::string& key : foreign)
        if (seen.contains(prefix + key)) throw Error(where + ": " + prefix + key + " is not a key of a " + t.detector + " target");
    const yaml::RangeCheck check{where};
    check(prefix + "identity", t.identity, t.identity >= 0, ">= 0");
    if (t.detector == "cascade") {
        if (t.cascade.empty()) throw Error(where + ": " + prefix + "cascade is missing: a cascade target needs its XML file");
        check(prefix + "scale_factor", t.scale_factor, t.scale_factor > 1 && t.scale_factor <= 2, "1 < scale_factor <= 2");
        check(prefix + "min_neighbors", t.min_neighbors, t.min_neighbors >= 0, ">= 0");
        check(prefix + "min_size", t.min_size, t.min_size >= 1, ">= 1");
    } else {
        check(prefix + "marker_length", t.marker_length, t.marker_length > 0, "> 0 metres");
        check(prefix + "corner_sigma", t.corner_sigma, t.corner_sigma > 0, "> 0 pixels");
        check_marker(t.dictionary, t.identity, prefix, "identity", where);
    }
}

void validate_world_marker(const TaskFile& task, const std::string& where) {
    const WorldMarkerConfig& w = *task.world_marker;
    if (!task.camera) throw Error(where + ": world_marker needs camera: its pose comes from the camera's intrinsics");
    const yaml::RangeCheck check{where};
    check("world_marker.id", w.id, w.id >= 0, ">= 0");
    check("world_marker.marker_length", w.marker_length, w.marker_length > 0, "> 0 metres");
    check("world_marker.still_pixels", w.still_pixels, w.still_pixels > 0, "> 0 pixels");
    check_marker(w.dictionary, w.id, "world_marker.", "id", where);
    for (std::size_t i = 0; i < task.targets.size(); ++i) {
        const TargetSpec& t = task.targets[i];
        // One dictionary can begin another (DICT_4X4_50 is DICT_4X4_100's first 50): the bits decide.
        if (t.detector == "aruco" && same_marker(t.dictionary, t.identity, w.dictionary, w.id))
            throw Error(where + ": targets[" + std::to_string(i) + "] is marker " + std::to_string(t.identity) + " of " +
                        t.dictionary + ", the world marker (" + std::to_string(w.id) + " of " + w.dictionary +
                        "): give the world marker another id");
    }
}

}  // namespace

TaskFile parse_task(const std::string& text, const std::string& where, const std::filesystem::path& folder) {
    TaskFile task;
    task.folder = folder;
    std::set<std::string> seen;
    yaml::read_mapping(yaml::parse(text, where), "", task_fields(), where, seen, task);
    if (task.targets.empty()) throw Error(where + ": targets is missing or empty: a task needs at least one target");
    for (std::size_t i = 0; i < task.targets.size(); ++i)
        validate_target(task.targets[i], "targets[" + std::to_string(i) + "].", seen, where);
    yaml::RangeCheck{where}("operation_frames", task.operation_frames, task.operation_frames >= 1, ">= 1");
    if (task.camera) {
        const yaml::RangeCheck check{where};
        check("camera.fx", task.camera->fx, task.camera->fx > 0, "> 0");
        check("camera.fy", task.camera->fy, task.camera->fy > 0, "> 0");
    }
    if (task.world_marker) validate_world_marker(task, where);
    validate(task.host, where);
    return task;
}

TaskFile load_task(const std::filesystem::path& path) {
    return parse_task(yaml::read_file(path, "task file"), path.string(), path.parent_path());
}

std::vector<TaskTarget> make_task(const TaskFile& task, const std::string& where) {
    std::vector<TaskTarget> targets;
    for (std::size_t i = 0; i < task.targets.size(); ++i) {
        const TargetSpec& t = task.targets[i];
        const std::string key = "targets[" + std::to_string(i) + "]";
        try {
            std::shared_ptr<Detector> detector;
            if (t.detector == "cascade") {
                const std::filesystem::path given(t.cascade);
                const std::filesystem::path file = given.is_absolute() ? given : task.folder / given;
                detector = std::make_shared<CascadeDetector>(CascadeDetectorConfig{
                    file, t.identity, t.scale_factor, t.min_neighbors, t.min_size});
            } else {
                detector = std::make_shared<ArucoDetector>(ArucoDetectorConfig{t.dictionary, t.marker_length, task.camera, t.corner_sigma});
            }
            targets.push_back({t.name, std::move(detector), t.identity});
        } catch (const Error& e) {
            throw Error(where + ": " + key + ": " + e.what());
        }
    }
    return targets;
}

}  // namespace saccade
