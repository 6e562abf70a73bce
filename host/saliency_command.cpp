#include "saliency_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include "cli_support.hpp"
#include "heatmap.hpp"
#include "input_file.hpp"
#include "saccade/saccade.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;  // keeps the keys in the documented order

struct SaliencyOptions {
    std::vector<std::string> inputs;
    std::string out;
    BackendOptions backend;
    std::string config_file;
    int fixations = 5;
    int every = 1;
};

struct SurprisePeak {
    cv::Point2f position;  // input pixel coordinates
    double bits = 0;
};

SurprisePeak find_surprise_peak(const Maps& maps) {
    SurprisePeak peak;
    cv::Point where;
    cv::minMaxLoc(maps.surprise, nullptr, &peak.bits, nullptr, &where);
    peak.position = maps.to_input(where);
    return peak;
}

Json describe_frame(const std::string& input, long frame, const Maps& maps, const std::vector<Fixation>& fixations,
                    const std::optional<SurprisePeak>& peak) {
    Json fixation_list = Json::array();
    for (const Fixation& fixation : fixations)
        fixation_list.push_back({{"x", fixation.position.x}, {"y", fixation.position.y}, {"value", fixation.value}});
    Json surprise_peak;  // null without a previous frame
    if (peak) surprise_peak = {{"x", peak->position.x}, {"y", peak->position.y}, {"bits", peak->bits}};
    return {{"input", input},
            {"frame", frame},
            {"width", maps.input_size.width},
            {"height", maps.input_size.height},
            {"map_width", maps.saliency.cols},
            {"map_height", maps.saliency.rows},
            {"fixations", fixation_list},
            {"surprise_peak", surprise_peak}};
}

// Flushed line by line, so that a program reading the output sees each frame as it is done.
void print(const Json& record) { std::cout << record.dump() << std::endl; }

fs::path make_output_folder(const fs::path& out, const fs::path& input) {
    const fs::path folder = output_path(out, input.stem().string());
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw Error("cannot create the output folder " + folder.string() + ": " + error.message());
    return folder;
}

void write_image(const fs::path& file, const cv::Mat& image) {
    if (!cv::imwrite(file.string(), image)) throw Error("cannot write " + file.string());
}

fs::path frame_file(const fs::path& folder, long frame, const std::string& map_name) {
    return output_path(folder, fmt::format("frame_{:06d}_{}.tiff", frame, map_name));
}

class SaliencyRun {
public:
    explicit SaliencyRun(const SaliencyOptions& options)
        : options_(options), config_(cli::load_itti_config(options.config_file, "saliency")),
          pipeline_(config_, options.backend.parsed(), options.backend.pipeline_options()) {
        notice_.show(pipeline_.notice());
    }

    void process(const std::string& input) {
        try {
            check_input_file(input);
            if (has_image_extension(input)) process_image(input);
            else process_video(input);
        } catch (const Error& error) {
            throw Error(input + ": " + error.what());
        }
    }

private:
    std::vector<Fixation> fixate(const Maps& maps) const {
        return attend(maps.saliency, maps.input_size, options_.fixations, config_.fixations);
    }

    void process_image(const std::string& input) {
        const cv::Mat image = read_image(input);
        pipeline_.reset();  // images are independent of each other
        const Maps& maps = pipeline_.process(image);
        const std::vector<Fixation> fixations = fixate(maps);
        notice_.show(pipeline_.notice());
        const fs::path folder = make_output_folder(options_.out, input);
        write_image(output_path(folder, "saliency.tiff"), maps.saliency);
        for (int f = 0; f < feature_count; ++f)
            write_image(output_path(folder, "conspicuity_" + to_string(Feature(f)) + ".tiff"), maps.conspicuity[f]);
        write_image(output_path(folder, "heatmap.png"), render_heatmap(image, maps.saliency, fixations));
        print(describe_frame(input, 0, maps, fixations, std::nullopt));
    }

    // All frames go through the pipeline, as one sequence, so that surprise compares each frame
    // with the one before; --every only thins out the files written.
    void process_video(const std::string& input) {
        cv::VideoCapture video = open_video(input);
        if (!video.isOpened()) throw Error("neither an image (by its extension) nor a video that OpenCV can open");
        const long declared_frames = std::lround(video.get(cv::CAP_PROP_FRAME_COUNT));  // <= 0: unknown
        if (declared_frames <= 0)
            spdlog::warn("{}: the container declares no frame count, so a truncated video goes unnoticed", input);
        const fs::path folder = make_output_folder(options_.out, input);
        pipeline_.reset();
        ProgressLine progress(fs::path(input).filename().string(), declared_frames);
        long frame = 0;
        for (cv::Mat image; video.read(image); ++frame) {
            const Maps& maps = pipeline_.process(image);
            notice_.show(pipeline_.notice());
            if (frame % options_.every == 0) {
                write_image(frame_file(folder, frame, "saliency"), maps.saliency);
                write_image(frame_file(folder, frame, "surprise"), maps.surprise);
            }
            const auto peak = frame == 0 ? std::nullopt : std::optional(find_surprise_peak(maps));
            print(describe_frame(input, frame, maps, fixate(maps), peak));
            progress.show(frame + 1);
        }
        if (frame == 0) throw Error("no frame of the video can be decoded");
        if (frame < declared_frames)
            throw Error(fmt::format("the video breaks off after {} of the {} frames its container declares "
                                    "(truncated or corrupt)", frame, declared_frames));
    }

    const SaliencyOptions& options_;
    Config config_;
    Pipeline pipeline_;
    NoticeLine notice_;
};

void run_saliency(const SaliencyOptions& options) {
    SaliencyRun run(options);
    for (const std::string& input : options.inputs) run.process(input);
}

}  // namespace

void add_saliency_command(CLI::App& app) {
    auto options = std::make_shared<SaliencyOptions>();
    CLI::App* command = app.add_subcommand(
        "saliency", "Write the saliency and surprise maps of images and videos; one JSON line per image or frame");
    command->footer(
        "An image's files go to DIR/<stem>/: saliency.tiff, conspicuity_{intensity,color,orientation}.tiff "
        "(float32, at the map level) and heatmap.png (the saliency map over the image, fixations numbered). "
        "A video is one sequence; its files go to DIR/<stem>/frame_NNNNNN_{saliency,surprise}.tiff.\n"
        "Each image or frame prints one JSON line on stdout: input, frame (from 0), width, height, map_width, "
        "map_height, fixations [{x, y, value}] and surprise_peak {x, y, bits} (null for an image and a video's "
        "first frame); positions in input pixels.\n"
        "An error stops at the input that has it, with one line on stderr and exit status 2; what was written "
        "for earlier inputs stays.");
    command->add_option("INPUT", options->inputs, "image or video files, processed in order; images independently")
        ->required();
    command->add_option("--out", options->out, "the folder to write the maps into (created if missing)")
        ->type_name("DIR")
        ->required();
    add_backend_options(*command, options->backend);
    command->add_option("--config", options->config_file, "a YAML configuration file (default: the built-in defaults)")
        ->type_name("FILE");
    command->add_option("--fixations", options->fixations, "how many fixations to attend on each saliency map (K >= 0)")
        ->type_name("K")
        ->check(at_least(0))
        ->capture_default_str();
    command->add_option("--every", options->every,
                        "write the files of every N-th video frame only, N >= 1 (every frame is still processed "
                        "and printed)")
        ->type_name("N")
        ->check(at_least(1))
        ->capture_default_str();
    command->callback([options] { run_saliency(*options); });
}

}  // namespace saccade::cli
