// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/cli_support.hpp"

#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <limits>

#include <opencv2/core/utils/logger.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "saccade/error.hpp"

namespace saccade::cli {

ProgressLine::ProgressLine(std::string name, long total, bool quiet, std::string unit)
    : name_(std::move(name)), unit_(std::move(unit)), total_(total), enabled_(!quiet && isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() {
    if (shown_) std::fputc('\n', stderr);
}

void ProgressLine::show(long done, const std::string& extra) {
    if (!enabled_) return;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = seconds > 0 ? done / seconds : 0;
    std::string line = name_ + ": " + unit_ + " " + std::to_string(done);
    if (total_ > 0) line += "/" + std::to_string(total_);
    if (rate > 0) {
        line += fmt::format(", {:.1f}/s", rate);
        if (total_ > done) {
            const long eta = std::lround((total_ - done) / rate);
            line += fmt::format(", ETA {}:{:02d}", eta / 60, eta % 60);
        }
    }
    if (!extra.empty()) line += " " + extra;
    std::fprintf(stderr, "\r%s\033[K", line.c_str());
    std::fflush(stderr);
    shown_ = true;
}

namespace {

template <class Source>
cv::VideoCapture open_quietly(const Source& source, int api = cv::CAP_ANY) {
    const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    cv::VideoCapture video(source, api);
    cv::utils::logging::setLogLevel(level);
    return video;
}

}  // namespace

cv::VideoCapture open_video(const std::string& path) { return open_quietly(path); }

// V4L2 first, where there is one: its read waits at most OPENCV_VIDEOIO_V4L_SELECT_TIMEOUT
// seconds (10 by default) for a frame and then fails, so a camera that hangs ends the run like
// one that is unplugged. GStreamer, first in OpenCV's camera order on Debian, has no read
// timeout in OpenCV 4.6 (CAP_PROP_READ_TIMEOUT_MSEC is FFmpeg's only) and can wait for ever on a
// camera that stalls.
cv::VideoCapture open_camera(int index) {
    cv::VideoCapture camera = open_quietly(index, cv::CAP_V4L2);
    if (!camera.isOpened()) camera = open_quietly(index);
    if (!camera.isOpened()) throw Error("camera " + std::to_string(index) + " cannot be opened");
    return camera;
}

CLI::Validator at_least(int minimum) { return CLI::Range(minimum, std::numeric_limits<int>::max()).description(""); }

void add_backend_options(CLI::App& command, BackendOptions& options) {
    command.add_option("--backend", options.backend, "where the passes run: cpu, vulkan or auto")
        ->type_name("NAME")
        ->capture_default_str();
    command.add_option("--device", options.device,
                       "the Vulkan device for --backend vulkan or auto, an index from `saccade devices` "
                       "(default: SACCADE_VK_DEVICE, else a discrete GPU, then an integrated one, then a CPU device)")
        ->type_name("N")
        ->check(at_least(0));
}

void add_postprocess_options(CLI::App& command, Postprocess& steps, const std::string& what) {
    command.add_option("--blur", steps.blur, "blur " + what + ": a Gaussian of sigma S x the image width (0 <= S <= 1)")
        ->type_name("S")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    command.add_option("--center-bias", steps.center_bias,
                       "mix " + what + " with a centred Gaussian: (1 - W) map/max + W G (0 <= W <= 1); off unless asked")
        ->type_name("W")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
}

void NoticeLine::show(const std::string& notice) {
    if (notice == shown_) return;
    shown_ = notice;
    if (!notice.empty()) spdlog::warn("{}", notice);
}

std::string one_line(std::string message) {
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    std::ranges::replace(message, '\n', ' ');
    return message;
}

std::filesystem::path output_path(const std::filesystem::path& folder, const std::string& name) {
    if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
        throw Error("'" + name + "' cannot be a name inside the output folder " + folder.string() +
                    ": it would write elsewhere (rename the input)");
    const std::filesystem::path path = folder / name;
    if (std::filesystem::is_symlink(path))
        throw Error(path.string() + " is a symbolic link: saccade writes only inside the output folder");
    return path;
}

}  // namespace saccade::cli
