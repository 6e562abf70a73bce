// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/bench_command.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <memory>
#include <regex>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include "bench/command/bench_frames.hpp"
#include "bench/command/bench_report.hpp"
#include "bench/command/detection_rows.hpp"
#include "bench/command/memory_rows.hpp"
#include "bench/command/peer_rows.hpp"
#include "bench/command/pipeline_rows.hpp"
#include "bench/command/scaling_plot.hpp"
#include "bench/command/scaling_rows.hpp"
#include "app/cli_support.hpp"
#include "saccade/config.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

// Enough for lavapipe to compile its pipelines and OpenCV's motion saliency to settle.
constexpr int warmup_frames = 3;

struct BenchOptions {
    std::string size = "640x480";
    int frames = 50;
    std::string backend = "cpu";
    std::string json, plot, input;
    bool scaling = false;
};

// "WxH", each side large enough for the pass table's pyramid.
cv::Size parse_size(const std::string& text) {
    static const std::regex pattern(R"((\d{1,5})x(\d{1,5}))");
    std::smatch match;
    if (!std::regex_match(text, match, pattern))
        throw Error(fmt::format("--size: expected WIDTHxHEIGHT such as 640x480, got '{}'", text));
    const cv::Size size(std::stoi(match[1]), std::stoi(match[2]));
    const int min_side = Config{}.min_frame_side();
    if (std::min(size.width, size.height) < min_side)
        throw Error(fmt::format("--size {}: each side must be at least {} pixels (the pyramid's levels)", text, min_side));
    return size;
}

// The sample video scripts/setup fetches: SACCADE_DATA, as for the tests, else the build's data folder.
std::filesystem::path default_input() {
    const char* env = std::getenv("SACCADE_DATA");
    return std::filesystem::path(env ? env : SACCADE_DATA_DIR) / "vtest.avi";
}

void append(std::vector<TimingRow>& rows, std::vector<TimingRow> more) {
    rows.insert(rows.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
}

std::vector<Backend> backends_of(const std::string& choice) {
    if (choice == "all") return {Backend::cpu, Backend::vulkan};
    return {parse_backend(choice)};
}

// work(backend) for each backend, `what` naming the rows it makes. Without a Vulkan device the
// CPU rows still stand: the skip is said, not silent.
template <class F>
void for_each_backend(const std::vector<Backend>& backends, const std::string& what, ProgressLine& progress, long& step,
                      F&& work) {
    for (const Backend backend : backends) {
        progress.show(step++, what + " " + to_string(backend));
        try {
            work(backend);
        } catch (const Error& error) {
            if (backend != Backend::vulkan) throw;
            spdlog::warn("no vulkan {} rows: {}", what, error.what());
        }
    }
}

void write_plot(const std::vector<TimingRow>& rows, const std::filesystem::path& file) {
    if (!cv::imwrite(file.string(), plot_scaling(rows))) throw Error("bench: cannot write the plot " + file.string());
}

void bench(const BenchOptions& options) {
    const cv::Size size = parse_size(options.size);
    const std::string size_text = fmt::format("{}x{}", size.width, size.height);
    const std::filesystem::path input = options.input.empty() ? default_input() : std::filesystem::path(options.input);
    const std::vector<Backend> backends = backends_of(options.backend);
    ProgressLine progress("bench", 2 * static_cast<long>(backends.size()) + 2);
    long step = 0;
    BenchResults results;
    // First, before the bench has made threads or frames: each stream is forked from here.
    for_each_backend(backends, "memory", progress, step,
                     [&](Backend b) { results.memory.push_back(memory_row(b, input, warmup_frames + options.frames)); });

    const BenchFrames frames = read_bench_frames(input, size, warmup_frames + options.frames);
    std::vector<TimingRow>& rows = results.rows;
    rows.push_back(summarise("capture", "cpu", size_text, {frames.decode_ms.begin() + warmup_frames, frames.decode_ms.end()}));
    for_each_backend(backends, "maps", progress, step, [&](Backend b) {
        append(rows, pipeline_rows(b, frames.frames, warmup_frames, size_text));
        if (options.scaling) append(rows, scaling_rows(b, input, frames.frames, warmup_frames, size_text));
    });
    progress.show(step++, "detection");
    append(rows, detection_rows(frames.frames, warmup_frames, size_text));
    progress.show(step++, "opencv saliency");
    std::vector<TimingRow> peers = peer_rows(frames.frames, warmup_frames, size_text);
    add_ratios(peers, rows);
    append(rows, std::move(peers));

    const MachineInfo machine = describe_machine();
    print_table(results, machine, std::cout);
    if (!options.json.empty()) write_json(results, machine, options.json);
    if (!options.plot.empty()) write_plot(rows, options.plot);
}

}  // namespace

void add_bench_command(CLI::App& app) {
    auto options = std::make_shared<BenchOptions>();
    CLI::App* command = app.add_subcommand("bench", "Time the attention pipeline, the searches and OpenCV's saliency on real frames");
    command->footer(
        "Rows: capture (decode), maps (saliency and surprise, upload and download included) per backend, "
        "pass <name> (device time on Vulkan, wall time on the CPU), controller step, search 1|3 target(s) in FOA|whole "
        "image (Haar cascades; found: share of frames with a detection), opencv peers (vs_cpu, vs_vulkan: their median "
        "over saccade's maps median). Median, min and max over N frames after a warm-up of 3. device_MiB: the "
        "stream's Vulkan memory. Memory: a 1920x1080 stream through the pipeline and the controller, each in a process "
        "of its own forked first; that process's resident memory (rss) and its peak, the stream's share of it (rss "
        "after minus before the stream was made), its device memory.");
    command->add_option("--size", options->size, "the frame size the video is scaled to")->type_name("WxH")->capture_default_str();
    command->add_option("--frames", options->frames, "frames timed per row")->type_name("N")->check(at_least(1))->capture_default_str();
    command->add_option("--backend", options->backend, "cpu, vulkan or all (vulkan rows are skipped, with a warning, without a device)")
        ->type_name("NAME")
        ->check(CLI::IsMember({"cpu", "vulkan", "all"}))
        ->capture_default_str();
    command->add_option("--json", options->json, "also write the machine and the rows as JSON")->type_name("FILE");
    CLI::Option* scaling = command->add_flag(
        "--scaling", options->scaling,
        "also time the maps at 320x240 (a pyramid one octave shorter, which the row notes), 640x480, 1280x720 and "
        "1920x1080 and batches of 1, 2, 4 and 8 streams (each backend)");
    command->add_option("--plot", options->plot, "draw the scaling rows into a PNG")->type_name("FILE")->needs(scaling);
    command->add_option("--input", options->input, "the video (default: vtest.avi of the sample data)")->type_name("VIDEO");
    command->callback([options] { bench(*options); });
}

}  // namespace saccade::cli
