// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/scaling_rows.hpp"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "bench/command/bench_frames.hpp"
#include "bench/command/pipeline_rows.hpp"
#include "bench/command/stopwatch.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

namespace {

const std::array scaling_sizes{cv::Size(320, 240), cv::Size(640, 480), cv::Size(1280, 720), cv::Size(1920, 1080)};
constexpr std::array batch_streams{1, 2, 4, 8};

struct FittedConfig {
    Config config;
    std::string note;  // how its scales differ from the defaults; empty: they do not
};

// The default configuration; a frame smaller than its pyramid (levels 0…8: 256 pixels a side),
// such as 320×240, runs the same center–surround scales an octave lower for each octave missing
// (feature_maps.adapt: c ∈ {1, 2, 3}, maps at level 3, 8 levels), each with the same size
// relative to the frame. Said in the row, never silent.
FittedConfig fitted_config(cv::Size size) {
    FittedConfig fitted;
    const FeatureMapsConfig f = fitted.config.for_frame(size.width, size.height).feature_maps;
    if (f.map_level != FeatureMapsConfig{}.map_level)
        fitted.note = fmt::format("{} levels: c {}-{}, maps at level {}", std::ranges::max(f.centers) + std::ranges::max(f.deltas) + 1,
                                  f.centers.front(), f.centers.back(), f.map_level);
    return fitted;
}

}  // namespace

std::vector<TimingRow> scaling_rows(Backend backend, const std::filesystem::path& input,
                                    const std::vector<cv::Mat>& frames, int warmup, const std::string& size) {
    const std::string name = to_string(backend);
    const int count = static_cast<int>(frames.size());
    std::vector<TimingRow> rows;
    for (const cv::Size& scaled : scaling_sizes) {
        const FittedConfig fitted = fitted_config(scaled);
        Pipeline pipeline(fitted.config, backend);
        const auto ms = time_frames(read_bench_frames(input, scaled, count).frames, warmup,
                                    [&](const cv::Mat& frame) { pipeline.process(frame); });
        rows.push_back(summarise("scaling maps", name, fmt::format("{}x{}", scaled.width, scaled.height), ms));
        rows.back().device_mib = device_mib(pipeline);
        rows.back().note = fitted.note;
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
