#include "bench/memory_rows.hpp"

#include <fstream>

#include <fmt/format.h>

#include "attention_controller.hpp"
#include "bench/bench_frames.hpp"
#include "bench/cascades.hpp"
#include "bench/timing_row.hpp"
#include "host_config.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

namespace {

const cv::Size stream_size(1920, 1080);

struct Resident {
    double rss_mib = 0, peak_mib = 0;
};

// VmRSS and VmHWM of /proc/self/status (kB there: KiB).
Resident resident() {
    Resident r;
    std::ifstream status("/proc/self/status");
    for (std::string key; status >> key;) {
        double kib = 0;
        if (key == "VmRSS:" && status >> kib) r.rss_mib = kib / 1024;
        if (key == "VmHWM:" && status >> kib) r.peak_mib = kib / 1024;
    }
    return r;
}

// "5" to clear_refs sets VmHWM to the present VmRSS (Linux 4.0 and later), so that the peak is the
// stream's, not that of whatever the process did before. Where it cannot, the peak is the
// process's since its start: still an upper bound.
void reset_peak() { std::ofstream("/proc/self/clear_refs") << "5"; }

}  // namespace

MemoryRow memory_row(Backend backend, const std::filesystem::path& input, int frames) {
    LoopingVideo video(input, stream_size);
    reset_peak();
    const Resident before = resident();
    Pipeline pipeline(Config{}, backend);
    AttentionController controller(HostConfig{}, bench_task());
    cv::Mat frame;
    for (int i = 0; i < frames; ++i) {
        video.read(frame);
        controller.step(frame, pipeline.process(frame));
    }
    const Resident after = resident();
    return {.task = "stream through pipeline and controller",
            .backend = to_string(backend),
            .size = fmt::format("{}x{}", stream_size.width, stream_size.height),
            .frames = frames,
            .rss_mib = after.rss_mib,
            .peak_rss_mib = after.peak_mib,
            .stream_rss_mib = after.rss_mib - before.rss_mib,
            .device_mib = mebibytes(static_cast<double>(pipeline.device_memory_bytes()))};
}

}  // namespace saccade::cli
