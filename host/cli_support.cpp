#include "cli_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <limits>

#include <opencv2/core/utils/logger.hpp>

namespace saccade::cli {

ProgressLine::ProgressLine(std::string name, long total, bool quiet)
    : name_(std::move(name)), total_(total), enabled_(!quiet && isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() {
    if (shown_) std::fputc('\n', stderr);
}

void ProgressLine::show(long done, const std::string& extra) {
    if (!enabled_) return;
    if (total_ > 0)
        std::fprintf(stderr, "\r%s: frame %ld/%ld %s\033[K", name_.c_str(), done, total_, extra.c_str());
    else
        std::fprintf(stderr, "\r%s: frame %ld %s\033[K", name_.c_str(), done, extra.c_str());
    std::fflush(stderr);
    shown_ = true;
}

namespace {

template <class Source>
cv::VideoCapture open_quietly(const Source& source) {
    const auto level = cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    cv::VideoCapture video(source);
    cv::utils::logging::setLogLevel(level);
    return video;
}

}  // namespace

cv::VideoCapture open_video(const std::string& path) { return open_quietly(path); }
cv::VideoCapture open_camera(int index) { return open_quietly(index); }

CLI::Validator at_least(int minimum) { return CLI::Range(minimum, std::numeric_limits<int>::max()).description(""); }

}  // namespace saccade::cli
