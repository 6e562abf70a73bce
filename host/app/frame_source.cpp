// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/frame_source.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

#include <fmt/format.h>

#include "app/cli_support.hpp"
#include "app/input_file.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace fs = std::filesystem;

std::optional<int> camera_index(const std::string& input) {
    constexpr std::string_view prefix = "camera:";
    if (!input.starts_with(prefix)) return std::nullopt;
    int index = -1;
    const char* digits = input.data() + prefix.size();
    const auto [end, error] = std::from_chars(digits, input.data() + input.size(), index);
    if (error != std::errc() || end != input.data() + input.size() || index < 0)
        throw Error("a camera is camera:N with N a device number (0, 1, ...)");
    return index;
}

FrameSource::FrameSource(const std::string& input) : input_(input) {
    try {
        if (const auto index = camera_index(input)) {
            camera_ = true;
            video_ = std::make_unique<cv::VideoCapture>(open_camera(*index));
            return;
        }
    } catch (const Error& e) {
        throw Error(input + ": " + e.what());
    }
    if (fs::is_directory(input)) {
        for (const auto& entry : fs::directory_iterator(fs::path(input)))
            if (entry.is_regular_file() && has_image_extension(entry.path().string())) images_.push_back(entry.path());
        std::ranges::sort(images_);
        if (images_.empty()) throw Error(input + ": the folder holds no images");
        declared_ = static_cast<long>(images_.size());
        return;
    }
    try {
        check_input_file(input);
    } catch (const Error& e) {
        throw Error(input + ": " + e.what());
    }
    video_ = std::make_unique<cv::VideoCapture>(open_video(input));
    if (!video_->isOpened()) throw Error(input + ": not a video that OpenCV can open");
    declared_ = std::lround(video_->get(cv::CAP_PROP_FRAME_COUNT));
}

FrameSource::FrameSource(const std::string& name, std::unique_ptr<cv::VideoCapture> camera)
    : input_(name), video_(std::move(camera)), camera_(true) {
    if (!video_ || !video_->isOpened()) throw Error(name + ": the camera is not open");
}

bool FrameSource::read(cv::Mat& frame) {
    if (!images_.empty()) {
        if (read_ >= static_cast<long>(images_.size())) return false;
        try {
            frame = read_image(images_[read_].string());
        } catch (const Error& e) {
            throw Error(images_[read_].string() + ": " + e.what());
        }
    } else if (!video_->read(frame) || frame.empty()) {
        return false;
    }
    ++read_;
    return true;
}

void FrameSource::check_complete() const {
    if (read_ == 0) throw Error(input_.string() + ": no frame can be decoded");
    if (camera_) throw Error(input_.string() + ": the camera stopped delivering after " + std::to_string(read_) + " frames");
    if (read_ < declared_)
        throw Error(fmt::format("{}: the video breaks off after {} of the {} frames its container declares "
                                "(truncated or corrupt)", input_.string(), read_, declared_));
}

}  // namespace saccade::cli
