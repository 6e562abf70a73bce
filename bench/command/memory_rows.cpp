// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/memory_rows.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "saccade/attention/attention_controller.hpp"
#include "bench/command/bench_frames.hpp"
#include "bench/command/cascades.hpp"
#include "bench/command/timing_row.hpp"
#include "saccade/attention/host_config.hpp"
#include "saccade/config.hpp"
#include "saccade/error.hpp"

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

struct Measured {
    Resident after;
    double stream_rss_mib, device_mib;
};

Measured measure(Backend backend, const std::filesystem::path& input, int frames) {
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
    return {after, after.rss_mib - before.rss_mib, mebibytes(static_cast<double>(pipeline.device_memory_bytes()))};
}

// In the child: the figures, or the error's text and status 1.
[[noreturn]] void measure_and_exit(int out, Backend backend, const std::filesystem::path& input, int frames) {
    int status = 0;
    try {
        const Measured measured = measure(backend, input, frames);
        if (write(out, &measured, sizeof measured) != static_cast<ssize_t>(sizeof measured)) status = 2;
    } catch (const std::exception& error) {
        const std::string what = error.what();
        status = write(out, what.data(), what.size()) == static_cast<ssize_t>(what.size()) ? 1 : 2;
    }
    _exit(status);  // not the parent's exit handlers
}

}  // namespace

MemoryRow memory_row(Backend backend, const std::filesystem::path& input, int frames) {
    int pipe_ends[2];
    if (pipe(pipe_ends) != 0) throw Error(fmt::format("bench: no pipe for the memory stream: {}", std::strerror(errno)));
    const pid_t child = fork();
    if (child < 0) throw Error(fmt::format("bench: cannot start the memory stream's process: {}", std::strerror(errno)));
    if (child == 0) {
        close(pipe_ends[0]);
        measure_and_exit(pipe_ends[1], backend, input, frames);
    }
    close(pipe_ends[1]);
    std::string reply;
    char buffer[4096];
    for (ssize_t n; (n = read(pipe_ends[0], buffer, sizeof buffer)) != 0;) {
        if (n > 0) reply.append(buffer, static_cast<std::size_t>(n));
        else if (errno != EINTR) break;
    }
    close(pipe_ends[0]);
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 1) throw Error(reply);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || reply.size() != sizeof(Measured))
        throw Error(fmt::format("bench: the memory stream's process ended {}",
                                WIFSIGNALED(status) ? fmt::format("on signal {}", WTERMSIG(status)) : "without its figures"));
    Measured measured;
    std::memcpy(&measured, reply.data(), sizeof measured);
    return {.task = "stream through pipeline and controller",
            .backend = to_string(backend),
            .size = fmt::format("{}x{}", stream_size.width, stream_size.height),
            .frames = frames,
            .rss_mib = measured.after.rss_mib,
            .peak_rss_mib = measured.after.peak_mib,
            .stream_rss_mib = measured.stream_rss_mib,
            .device_mib = measured.device_mib};
}

}  // namespace saccade::cli
