// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Task files: the examples load and make their detectors; keys go where they belong.
#include <gtest/gtest.h>

#include "saccade/error.hpp"
#include "saccade/attention/task_file.hpp"

namespace saccade {
namespace {

const std::filesystem::path examples = std::filesystem::path(SACCADE_SOURCE_DIR) / "examples" / "tasks";

TEST(TaskFile, EveryExampleLoadsAndMakesItsDetectors) {
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(examples)) {
        const TaskFile task = load_task(entry.path());
        EXPECT_FALSE(task.targets.empty()) << entry.path();
        EXPECT_EQ(make_task(task, entry.path().string()).size(), task.targets.size()) << entry.path();
        ++files;
    }
    EXPECT_GE(files, 2);
}

TEST(TaskFile, ReadsEveryKeyIntoItsField) {
    const TaskFile task = parse_task(R"(targets:
  - {name: a, detector: aruco, identity: 4, dictionary: DICT_5X5_50, marker_length: 0.3, corner_sigma: 0.7}
  - {name: b, detector: cascade, cascade: c.xml, scale_factor: 1.2, min_neighbors: 5, min_size: 30}
operation_frames: 12
camera: {fx: 500, fy: 510, cx: 320, cy: 240}
switching: {L: 7, uncertainty_threshold: 0.2}
foa: {map: saliency, surprise_floor: 0.02, fraction: 0.4, margin: 0.5, min_side: 40, max_side: 300, ior_decay: 0.8}
tracking: {image: {measurement_sigma: 3, initial_position_sigma: 6}, space: {acceleration_sigma: 0.0001},
           orientation_sigma: 0.002, position_sigma: 0.02}
)", "t.yaml", "/tasks");
    ASSERT_EQ(task.targets.size(), 2u);
    EXPECT_EQ(task.targets[0].identity, 4);
    EXPECT_EQ(task.targets[0].dictionary, "DICT_5X5_50");
    EXPECT_DOUBLE_EQ(task.targets[0].marker_length, 0.3);
    EXPECT_DOUBLE_EQ(task.targets[0].corner_sigma, 0.7);
    EXPECT_EQ(task.targets[1].cascade, "c.xml");
    EXPECT_DOUBLE_EQ(task.targets[1].scale_factor, 1.2);
    EXPECT_EQ(task.targets[1].min_size, 30);
    EXPECT_EQ(task.operation_frames, 12);
    ASSERT_TRUE(task.camera.has_value());
    EXPECT_DOUBLE_EQ(task.camera->fy, 510);
    EXPECT_EQ(task.host.switching.L, 7);
    EXPECT_EQ(task.host.foa.map, AttentionMap::saliency);
    EXPECT_FLOAT_EQ(task.host.foa.ior_decay, 0.8f);
    EXPECT_FLOAT_EQ(task.host.foa.surprise_floor, 0.02f);
    EXPECT_FLOAT_EQ(task.host.tracking.image.measurement_sigma, 3);
    EXPECT_FLOAT_EQ(task.host.tracking.space.acceleration_sigma, 0.0001f);
    EXPECT_FLOAT_EQ(task.host.tracking.image.initial_position_sigma, 6);
    EXPECT_FLOAT_EQ(task.host.tracking.orientation_sigma, 0.002f);
    EXPECT_FLOAT_EQ(task.host.tracking.position_sigma, 0.02f);
    EXPECT_EQ(task.folder, "/tasks");
    try {
        make_task(task, "t.yaml");
        ADD_FAILURE() << "made a cascade from a file that is not there";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("t.yaml: targets[1]: cascade file /tasks/c.xml does not exist"), std::string::npos)
            << e.what();
    }
}

TEST(TaskFile, ReadsAndChecksTheWorldMarker) {
    const std::string camera = "camera: {fx: 500, fy: 500, cx: 320, cy: 240}\n";
    const std::string target = "targets:\n  - {name: s, detector: aruco, identity: 3}\n";
    const TaskFile task = parse_task(target + camera +
                                         "world_marker: {id: 7, dictionary: DICT_5X5_50, marker_length: 0.4, "
                                         "still_pixels: 3}\n",
                                     "t.yaml", "/tasks");
    ASSERT_TRUE(task.world_marker.has_value());
    EXPECT_EQ(task.world_marker->id, 7);
    EXPECT_EQ(task.world_marker->dictionary, "DICT_5X5_50");
    EXPECT_DOUBLE_EQ(task.world_marker->marker_length, 0.4);
    EXPECT_DOUBLE_EQ(task.world_marker->still_pixels, 3);
    EXPECT_FALSE(parse_task(target, "t.yaml", "/tasks").world_marker.has_value());

    const auto error = [&](const std::string& text) {
        try {
            parse_task(text, "t.yaml", "/tasks");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error(target + "world_marker: {id: 0}\n").find("world_marker needs camera"), std::string::npos);
    EXPECT_NE(error(target + camera + "world_marker: {id: 3}\n").find("targets[0] is marker 3 of DICT_4X4_50, the world marker"),
              std::string::npos);
    EXPECT_NE(error(target + camera + "world_marker: {dictionary: DICT_9X9}\n").find("world_marker.dictionary: unknown ArUco dictionary"),
              std::string::npos);
    EXPECT_NE(error(target + camera + "world_marker: {still_pixels: 0}\n").find("world_marker.still_pixels = 0 is out of range"),
              std::string::npos);
    EXPECT_NE(error(target + camera + "world_marker: {id: 3, dictionary: DICT_4X4_100}\n").find("the world marker (3 of DICT_4X4_100)"),
              std::string::npos) << "DICT_4X4_50 is DICT_4X4_100's beginning";
    EXPECT_EQ(error(target + camera + "world_marker: {id: 3, dictionary: DICT_5X5_50}\n"), "no error") << "another pattern";
    EXPECT_NE(error(target + camera + "world_marker: {id: 50}\n").find("world_marker.id = 50 is out of range: DICT_4X4_50 has the markers 0 … 49"),
              std::string::npos);
    EXPECT_NE(error("targets:\n  - {name: s, detector: aruco, identity: 60}\n").find("targets[0].identity = 60 is out of range"),
              std::string::npos);
    EXPECT_NE(error(target + camera + "world_marker: {size: 2}\n").find("unknown key world_marker.size"), std::string::npos);
}

}  // namespace
}  // namespace saccade
