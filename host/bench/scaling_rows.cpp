#include "bench/scaling_rows.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "bench/bench_frames.hpp"
#include "bench/stopwatch.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

namespace {

// Not 320×240: the default pyramid (levels 0…8) needs 256 pixels on each side.
const std::array scaling_sizes{cv::Size(640, 480), cv::Size(1280, 720), cv::Size(1920, 1080)};
constexpr std::array batch_streams{1, 2, 4, 8};

}  // namespace

std::vector<TimingRow> scaling_rows(Backend backend, const std::filesystem::path& input,
                                    const std::vector<cv::Mat>& frames, int warmup, const std::string& size) {
    const std::string name = to_string(backend);
    const int count = static_cast<int>(frames.size());
    std::vector<TimingRow> rows;
    for (const cv::Size& scaled : scaling_sizes) {
        Pipeline pipeline(Config{}, backend);
        const auto ms = time_frames(read_bench_frames(input, scaled, count).frames, warmup,
                                    [&](const cv::Mat& frame) { pipeline.process(frame); });
        rows.push_back(summarise("scaling maps", name, fmt::format("{}x{}", scaled.width, scaled.height), ms));
    }
    for (const int streams : batch_streams) {
        PipelineBatch batch(Config{}, streams, backend);
        std::vector<cv::Mat> batch_frames(static_cast<std::size_t>(streams));
        const auto ms = time_frames(frames, warmup, [&](const cv::Mat& frame) {
            std::ranges::fill(batch_frames, frame);
            batch.process(batch_frames);
        });
        rows.push_back(summarise(fmt::format("batch of {} streams", streams), name, size, ms));
    }
    return rows;
}

}  // namespace saccade::cli
