// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// `saccade run`: the attention controller over Megamind.avi with the face task, its outputs and
// their agreement, and the errors of task files and broken videos.
#include <algorithm>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "program_fixture.hpp"
#include "run_output_checks.hpp"
#include "saccade/version.hpp"
#include "test_data.hpp"

namespace {

using namespace saccade::test;

const fs::path face_task = fs::path(SACCADE_SOURCE_DIR) / "examples" / "tasks" / "megamind_face.yaml";

class RunTest : public ProgramFixture {
protected:
    ProgramResult run_task(const fs::path& input, const fs::path& task, const std::string& options = "") const {
        return run("run --input " + quoted(input) + " --task " + quoted(task) + " --out " + quoted(out()) + " " + options);
    }
    std::vector<json> timeline() const { return json_lines(read_text(out() / "timeline.jsonl")); }
};

// The transitions of the paper's Fig. 2, from and to.
const std::map<std::string, std::pair<std::string, std::string>> transition_states{
    {"bt", {"BU_s", "TD_s"}}, {"tt", {"TD_s", "TD_s"}}, {"tb", {"TD_s", "BU_s"}}, {"t1", {"TD_s", "TD_o"}},
    {"t2", {"TD_o", "BU_s"}}, {"b1", {"BU_s", "BU_e"}}, {"b2", {"BU_e", "BU_s"}}};

TEST_F(RunTest, FindsTheFaceInMegamindAndEveryStateChangeHasItsTransition) {
    const ProgramResult result = run_task(data_file("Megamind.avi"), face_task, "--max-frames 80 --quiet");
    ASSERT_EQ(result.status, 0) << result.err;
    const std::vector<json> lines = timeline();
    ASSERT_EQ(lines.size(), 80u);
    std::string state = "BU_s";  // a task starts in the searching mode
    bool found = false;
    for (const json& line : lines) {
        for (const char* key : {"frame", "mode", "state", "foa", "target", "detections", "uncertainty_bits", "estimate", "view_moved", "transitions", "ms"})
            ASSERT_TRUE(line.contains(key)) << key;
        for (const auto& name : line["transitions"]) {
            const auto& [from, to] = transition_states.at(name.get<std::string>());
            EXPECT_EQ(from, state) << name << " at frame " << line["frame"];
            state = to;
            found = found || name == "bt";
        }
        EXPECT_EQ(line["state"], state) << "frame " << line["frame"] << ": a state change without its transition";
    }
    EXPECT_TRUE(found) << "the face is never found (no bt)";

    // The summary and the video agree with the timeline.
    const json summary = json::parse(read_text(out() / "summary.json"));
    EXPECT_EQ(summary["frames"], 80);
    EXPECT_EQ(summary["saccade"]["version"], std::string(saccade::version()));
    EXPECT_EQ(summary["saccade"]["commit"], std::string(saccade::git_commit()));
    long per_state = 0, transitions = 0;
    for (const auto& [name, count] : summary["frames_per_state"].items()) per_state += count.get<long>();
    for (const json& line : lines) transitions += static_cast<long>(line["transitions"].size());
    EXPECT_EQ(per_state, 80);
    EXPECT_EQ(static_cast<long>(summary["transitions"].size()), transitions);
    expect_complete_outputs(out(), 80);
}

std::vector<std::string> states_of(const std::vector<json>& lines) {
    std::vector<std::string> states;
    for (const json& line : lines) states.push_back(line["state"]);
    return states;
}

TEST_F(RunTest, TheVulkanBackendGoesThroughTheSameStatesAsTheCpu) {
    const fs::path video = data_file("Megamind.avi");
    ASSERT_EQ(run_task(video, face_task, "--max-frames 40 --quiet").status, 0);
    const auto on_cpu = states_of(timeline());
    const ProgramResult vulkan = run_task(video, face_task, "--max-frames 40 --quiet --backend vulkan");
    ASSERT_EQ(vulkan.status, 0) << vulkan.err;
    EXPECT_EQ(states_of(timeline()), on_cpu);
    EXPECT_NE(std::find(on_cpu.begin(), on_cpu.end(), "TD_s"), on_cpu.end()) << "the face is found";
}

TEST_F(RunTest, ATaskFileErrorNamesTheKey) {
    const fs::path video = data_file("Megamind.avi");
    const auto task = [&](const std::string& name, const std::string& text) {
        write_text(temp(name), text);
        return temp(name);
    };
    expect_failure(run_task(video, task("missing.yaml", "targets:\n  - {name: face, detector: cascade, cascade: nowhere.xml}\n")),
                   "targets[0]: cascade file");
    expect_failure(run_task(video, task("kind.yaml", "targets:\n  - {name: face, detector: yolo}\n")),
                   "targets[0].detector = 'yolo' is unknown");
    expect_failure(run_task(video, task("value.yaml", "targets:\n  - {name: s, detector: aruco, identity: 3}\nswitching: {L: -1}\n")),
                   "switching.L = -1 is out of range");
    expect_failure(run_task(video, task("typo.yaml", "targets:\n  - {name: s, detector: aruco}\nfoa: {fracton: 0.5}\n")),
                   "unknown key foa.fracton");
    expect_failure(run_task(video, task("foreign.yaml", "targets:\n  - {name: s, detector: aruco, cascade: x.xml}\n")),
                   "targets[0].cascade is not a key of a aruco target");
    expect_failure(run_task(video, task("empty.yaml", "operation_frames: 5\n")), "targets is missing");
    expect_failure(run_task(video, temp("absent.yaml")), "no such task file");
    expect_failure(run_task("camera:99", face_task), "camera 99 cannot be opened");
    expect_failure(run_task("camera:x", face_task), "a camera is camera:N");
    expect_failure(run_task(temp("nothing.avi"), face_task), "nothing.avi");
}

TEST_F(RunTest, AFolderOfImagesIsASequenceInNameOrder) {
    const fs::path folder = temp("frames");
    fs::create_directories(folder);
    cv::VideoCapture source(data_file("Megamind.avi").string());
    cv::Mat frame;
    for (int i = 0; i < 12 && source.read(frame); ++i) cv::imwrite((folder / cv::format("f%03d.png", i)).string(), frame);
    write_text(folder / "notes.txt", "not an image: skipped");
    const ProgramResult result = run_task(folder, face_task, "--quiet");
    ASSERT_EQ(result.status, 0) << result.err;
    expect_complete_outputs(out(), 12);
    fs::create_directories(temp("empty"));
    expect_failure(run_task(temp("empty"), face_task), "the folder holds no images");
}

TEST_F(RunTest, AnOutputFolderThatCannotBeWrittenIsRefused) {
    expect_failure(run("run --input " + quoted(data_file("Megamind.avi")) + " --task " + quoted(face_task) + " --out /proc/saccade"),
                   "cannot create the output folder /proc/saccade");
    expect_failure(run("demo --frames 2 --out /proc/saccade"), "cannot create the output folder /proc/saccade");
}

TEST_F(RunTest, ATruncatedVideoStopsWithCompleteOutputsForTheFramesBefore) {
    const fs::path video = temp("cut.avi");
    {
        cv::VideoCapture source(data_file("Megamind.avi").string());
        cv::VideoWriter writer;
        cv::Mat frame;
        for (int i = 0; i < 30 && source.read(frame); ++i) {
            if (!writer.isOpened()) writer.open(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 25, frame.size());
            writer.write(frame);
        }
    }
    fs::resize_file(video, fs::file_size(video) * 6 / 10);
    const ProgramResult result = run_task(video, face_task, "--quiet");
    expect_failure(result, "breaks off");
    const auto lines = timeline();
    EXPECT_GT(lines.size(), 5u);
    EXPECT_LT(lines.size(), 30u);
    expect_complete_outputs(out(), static_cast<long>(lines.size()));
}

}  // namespace
