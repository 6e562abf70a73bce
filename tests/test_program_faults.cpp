// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The program under faults and untrusted inputs: a device lost midway (SACCADE_VK_FAULT) is one
// line and status 2 with every output of the frames before it complete, or with --backend auto a
// one-line notice and a run that goes on on the CPU; output names that would leave the output
// folder, symbolic links in it, and oversized or special files as configuration or task.
#include <sys/stat.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "program_fixture.hpp"
#include "run_output_checks.hpp"
#include "test_data.hpp"

namespace {

using namespace saccade::test;

const fs::path face_task = fs::path(SACCADE_SOURCE_DIR) / "examples" / "tasks" / "megamind_face.yaml";

class ProgramFaults : public ProgramFixture {
protected:
    // The Gpu's warm-up is the process's first submit: submit:N loses the device at frame N − 2.
    ProgramResult run_losing_device(const std::string& backend, int nth_submit, int frames) const {
        return run("run --input " + quoted(data_file("Megamind.avi")) + " --task " + quoted(face_task) + " --out " +
                   quoted(out()) + " --quiet --backend " + backend + " --max-frames " + std::to_string(frames),
                   "SACCADE_VK_FAULT=submit:" + std::to_string(nth_submit));
    }
};

TEST_F(ProgramFaults, ALostDeviceStopsTheRunWithEveryOutputOfTheFramesBeforeComplete) {
    const ProgramResult result = run_losing_device("vulkan", 6, 10);
    expect_failure(result, "was lost while running a frame (VK_ERROR_DEVICE_LOST)");
    expect_complete_outputs(out(), 4);  // frames 0–3 ran, frame 4 lost the device
}

TEST_F(ProgramFaults, AutoFallsBackToTheCpuWhenTheDeviceIsLostAndSaysSoInOneLine) {
    const ProgramResult result = run_losing_device("auto", 6, 10);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
    EXPECT_NE(result.err.find("the Vulkan device was lost, continuing on the CPU backend"), std::string::npos) << result.err;
    expect_complete_outputs(out(), 10);
}

TEST_F(ProgramFaults, AnInputNameThatWouldLeaveTheOutputFolderIsRefused) {
    // "...png": its stem is "..", so DIR/<stem>/ would be DIR's parent.
    const fs::path image = temp("...png");
    fs::copy_file(data_file("fruits.jpg"), temp("fruits.jpg"));
    cv::imwrite(image.string(), cv::imread(temp("fruits.jpg").string()));
    const ProgramResult result = run("saliency " + quoted(image) + " --out " + quoted(out()));
    expect_failure(result, "'..' cannot be a name inside the output folder");
    EXPECT_FALSE(fs::exists(temp("saliency.tiff"))) << "written outside the output folder";
}

TEST_F(ProgramFaults, ASymbolicLinkInTheOutputFolderIsNotWrittenThrough) {
    fs::create_directories(out());
    const fs::path outside = temp("outside.txt");
    write_text(outside, "keep me\n");
    fs::create_symlink(outside, out() / "timeline.jsonl");
    const ProgramResult result = run("run --input " + quoted(data_file("Megamind.avi")) + " --task " + quoted(face_task) +
                                     " --out " + quoted(out()) + " --quiet --max-frames 2");
    expect_failure(result, "timeline.jsonl is a symbolic link");
    EXPECT_EQ(read_text(outside), "keep me\n");
}

TEST_F(ProgramFaults, ATaskOrConfigurationThatIsNoRegularFileOrTooLargeIsRefusedBeforeReading) {
    const std::string input = " --input " + quoted(data_file("Megamind.avi")) + " --out " + quoted(out()) + " --quiet";
    expect_failure(run("run --task /dev/zero" + input), "/dev/zero: not a regular file");
    const fs::path fifo = temp("task.fifo");
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    expect_failure(run("run --task " + quoted(fifo) + input), "not a regular file");  // no hang on a FIFO
    const fs::path large = temp("large.yaml");
    write_text(large, "# " + std::string(2 << 20, 'x') + "\n");
    expect_failure(run("run --task " + quoted(large) + input), "at most 1048576 (1 MiB) are read");
    expect_failure(run("run --task " + quoted(face_task) + " --config " + quoted(large) + input),
                   "at most 1048576 (1 MiB) are read");
    const fs::path task = temp("task.yaml");
    write_text(task, "targets:\n  - name: face\n    detector: cascade\n    cascade: /dev/zero\n");
    expect_failure(run("run --task " + quoted(task) + input), "is not a regular file");
}

// Headers that declare 65535 × 65535 pixels (more than 10^8: beyond any machine with less
// than 128 GiB) are refused before the decoder allocates the image.
TEST_F(ProgramFaults, AnImageThatDeclaresMorePixelsThanFitIsRefusedBeforeDecoding) {
    std::string jpeg = read_text(data_file("fruits.jpg"));
    const std::size_t sof = jpeg.find("\xFF\xC0");
    ASSERT_NE(sof, std::string::npos) << "fruits.jpg is a baseline JPEG";
    jpeg.replace(sof + 5, 4, "\xFF\xFF\xFF\xFF");
    write_text(temp("huge.jpg"), jpeg);
    expect_failure(run("saliency " + quoted(temp("huge.jpg")) + " --out " + quoted(out())), "the image declares 4294836225 pixels");
    std::string png = read_text(data_file("smarties.png"));
    png.replace(16, 8, std::string("\x00\x00\xFF\xFF\x00\x00\xFF\xFF", 8));  // IHDR width, height
    write_text(temp("huge.png"), png);
    expect_failure(run("saliency " + quoted(temp("huge.png")) + " --out " + quoted(out())), "the image declares 4294836225 pixels");
}

}  // namespace
