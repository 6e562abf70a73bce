// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the subcommands of the program share: the progress line, opening videos quietly, option
// validators.
#include <chrono>
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/config.hpp"
#include "saccade/pipeline.hpp"
#include "saccade/postprocess.hpp"

namespace saccade::cli {

// "name: frame 120/795, 31.2/s, ETA 0:21 …" on stderr, rewritten in place; only on a terminal,
// where a person waits for a long run (in a log file it would be clutter), and not when silenced.
// The rate counts from the line's construction; the ETA needs a known total.
class ProgressLine {
public:
    ProgressLine(std::string name, long total, bool quiet = false, std::string unit = "frame");
    ProgressLine(const ProgressLine&) = delete;
    ProgressLine& operator=(const ProgressLine&) = delete;
    // Ends the line, so that what follows (an error message, the shell prompt) starts on a new one.
    ~ProgressLine();
    void show(long done, const std::string& extra = {});

private:
    std::string name_, unit_;
    long total_;
    bool enabled_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// OpenCV logs every backend that fails to open the file (GStreamer, image sequences, ...): for a
// file that is not a video the one message that matters is the program's.
cv::VideoCapture open_video(const std::string& path);
// A camera's read gives up after OpenCV's V4L2 timeout where V4L2 can open it (cli_support.cpp).
// Throws saccade::Error ("camera N cannot be opened") when no backend opens it.
cv::VideoCapture open_camera(int index);

// An integer option's lower bound, without CLI11's INT_MAX upper bound in the help.
CLI::Validator at_least(int minimum);

// --backend and --device, as every subcommand that runs the passes has them.
struct BackendOptions {
    std::string backend = "cpu";
    int device = -1;  // −1: SACCADE_VK_DEVICE, else the preferred device
    Backend parsed() const { return parse_backend(backend); }
    PipelineOptions pipeline_options() const { return {.device = device}; }
};
void add_backend_options(CLI::App& command, BackendOptions& options);
// --blur S and --center-bias W (saccade/postprocess.hpp) for `what` they apply to.
void add_postprocess_options(CLI::App& command, Postprocess& steps, const std::string& what);

// Says a pipeline's notice (why `auto` runs on the CPU) on stderr in one line, each time it
// changes: at the start when no Vulkan device works, mid-run when the device is lost.
class NoticeLine {
public:
    void show(const std::string& notice);

private:
    std::string shown_;
};

// Some messages (OpenCV's among them) span lines; the convention is one line per error.
std::string one_line(std::string message);

// folder / name for a file or folder the program writes, refused (saccade::Error) when the name
// would leave the folder (empty, ".", "..", a path separator: a name made from an input's
// name) or the path is a symbolic link (which would write wherever it points).
std::filesystem::path output_path(const std::filesystem::path& folder, const std::string& name);

}  // namespace saccade::cli
