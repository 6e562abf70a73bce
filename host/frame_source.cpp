#include "frame_source.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "cli_support.hpp"
#include "input_file.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace fs = std::filesystem;

FrameSource::FrameSource(const fs::path& input) : input_(input) {
    if (fs::is_directory(input)) {
        for (const auto& entry : fs::directory_iterator(input))
            if (entry.is_regular_file() && has_image_extension(entry.path().string())) images_.push_back(entry.path());
        std::ranges::sort(images_);
        if (images_.empty()) throw Error(input.string() + ": the folder holds no images");
        declared_ = static_cast<long>(images_.size());
        return;
    }
    check_input_file(input.string());
    video_ = open_video(input.string());
    if (!video_.isOpened()) throw Error(input.string() + ": not a video that OpenCV can open");
    declared_ = std::lround(video_.get(cv::CAP_PROP_FRAME_COUNT));
}

bool FrameSource::read(cv::Mat& frame) {
    if (!images_.empty()) {
        if (read_ >= static_cast<long>(images_.size())) return false;
        frame = read_image(images_[read_].string());
    } else if (!video_.read(frame)) {
        return false;
    }
    ++read_;
    return true;
}

void FrameSource::check_complete() const {
    if (read_ == 0) throw Error(input_.string() + ": no frame can be decoded");
    if (read_ < declared_)
        throw Error(fmt::format("{}: the video breaks off after {} of the {} frames its container declares "
                                "(truncated or corrupt)", input_.string(), read_, declared_));
}

}  // namespace saccade::cli
