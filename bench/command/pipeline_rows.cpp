// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/pipeline_rows.hpp"

#include <algorithm>

#include "saccade/attention/attention_controller.hpp"
#include "bench/command/cascades.hpp"
#include "bench/command/stopwatch.hpp"
#include "saccade/attention/host_config.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

namespace {

// Per pass, in pass-table order, the milliseconds of each timed frame (device time on Vulkan,
// wall time on the CPU).
class PassSeries {
public:
    void add(const std::vector<PassTime>& times) {
        for (const PassTime& t : times) {
            auto it = std::ranges::find(names_, t.pass);
            if (it == names_.end()) {
                names_.push_back(t.pass);
                ms_.emplace_back();
                it = names_.end() - 1;
            }
            ms_[static_cast<std::size_t>(it - names_.begin())].push_back(t.ms);
        }
    }
    void append_rows(const std::string& backend, const std::string& size, std::vector<TimingRow>& rows) const {
        for (std::size_t i = 0; i < names_.size(); ++i) rows.push_back(summarise("pass " + names_[i], backend, size, ms_[i]));
    }

private:
    std::vector<std::string> names_;
    std::vector<std::vector<double>> ms_;
};

std::vector<double> time_controller(Backend backend, const std::vector<cv::Mat>& frames, int warmup) {
    AttentionController controller(HostConfig{}, bench_task(), Pipeline(Config{}, backend));
    return time_frames(frames, warmup, [&](const cv::Mat& frame) { controller.step(frame); });
}

}  // namespace

std::optional<double> device_mib(const Pipeline& pipeline) {
    if (pipeline.backend() != Backend::vulkan) return std::nullopt;
    return mebibytes(static_cast<double>(pipeline.device_memory_bytes()));
}

std::vector<TimingRow> pipeline_rows(Backend backend, const std::vector<cv::Mat>& frames, int warmup,
                                     const std::string& size) {
    const std::string name = to_string(backend);
    Pipeline pipeline(Config{}, backend);
    PassSeries passes;
    int frame = 0;  // the pass times of the warm-up frames hold the pipelines' compilation: left out
    // Copying eight pass times is inside the timed call; it costs well under a microsecond.
    const std::vector<double> maps_ms = time_frames(frames, warmup, [&](const cv::Mat& image) {
        const Maps& maps = pipeline.process(image);
        if (frame++ >= warmup) passes.add(maps.pass_times);
    });
    std::vector<TimingRow> rows{summarise("maps", name, size, maps_ms)};
    rows.front().device_mib = device_mib(pipeline);
    passes.append_rows(name, size, rows);
    rows.push_back(summarise("controller step", name, size, time_controller(backend, frames, warmup)));
    return rows;
}

}  // namespace saccade::cli
