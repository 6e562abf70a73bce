#include "bench/bench_frames.hpp"

#include <opencv2/imgproc.hpp>

#include "bench/stopwatch.hpp"
#include "cli_support.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

BenchFrames read_bench_frames(const std::filesystem::path& video, cv::Size size, int count) {
    cv::VideoCapture capture = open_video(video.string());
    if (!capture.isOpened()) throw Error("bench: cannot open the video " + video.string());
    BenchFrames result;
    cv::Mat frame;
    while (static_cast<int>(result.frames.size()) < count) {
        bool read = false;
        const double ms = time_ms([&] { read = capture.read(frame); });
        if (!read) {
            if (result.frames.empty()) throw Error("bench: no frame could be read from " + video.string());
            capture.set(cv::CAP_PROP_POS_FRAMES, 0);
            continue;
        }
        result.decode_ms.push_back(ms);
        cv::Mat scaled;
        cv::resize(frame, scaled, size, 0, 0, cv::INTER_AREA);
        result.frames.push_back(std::move(scaled));
    }
    return result;
}

}  // namespace saccade::cli
