// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Task files: what `saccade run` looks for and how (targets with their detectors, the host's
// configuration), in YAML. examples/tasks/ has some; docs/host.md lists every key.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/world_marker.hpp"
#include "saccade/attention/host_config.hpp"
#include "saccade/attention/pinhole_camera.hpp"

namespace saccade {

struct TargetSpec {
    std::string name;
    std::string detector;  // "cascade" or "aruco"
    int identity = 0;      // aruco: the marker id; cascade: the identity its detections carry
    // cascade
    std::string cascade;   // the XML file; a relative path is relative to the task file's folder
    double scale_factor = 1.1;
    int min_neighbors = 3;
    int min_size = 24;
    // aruco
    std::string dictionary = "DICT_4X4_50";
    double marker_length = 0.2;  // metres
    double corner_sigma = 0.5;   // pixels
};

struct TaskFile {
    std::vector<TargetSpec> targets;
    // On plain video no robot acts: an operation (TD_o) counts as done after this many frames.
    int operation_frames = 30;
    std::optional<PinholeCamera> camera;  // for the ArUco pose; without it the tracker works in the image
    // A marker fixed in the scene that gives the camera's pose (it needs the camera): the targets'
    // positions are then tracked in its frame. Without it they are tracked in the camera's.
    std::optional<WorldMarkerConfig> world_marker;
    HostConfig host;
    std::filesystem::path folder;         // where relative paths in the file start
};

// Reads and checks a task file; throws saccade::Error naming the file, the key and the problem.
TaskFile load_task(const std::filesystem::path& path);
TaskFile parse_task(const std::string& yaml, const std::string& where, const std::filesystem::path& folder);

// The task's targets with their detectors made (a cascade file is loaded here: a missing or bad
// one is an Error naming its key).
std::vector<TaskTarget> make_task(const TaskFile& task, const std::string& where);

}  // namespace saccade
