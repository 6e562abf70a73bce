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
#include "fovea_attention.hpp"
#include "fovea_outputs.hpp"
#include "heatmap.hpp"
#include "input_file.hpp"
#include "saccade/saccade.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;  // keeps the keys in the documented order

struct SaliencyOptions {
    std::vector<std::string> inputs;
    std::vector<std::string> rights;  // model goncalves: the right image or video of each input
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

// --config FILE, or the defaults; --right is for the goncalves model's disparity, one a input.
Config load_saliency_config(const SaliencyOptions& options) {
    const Config config = options.config_file.empty() ? Config{} : load_config(options.config_file);
    if (options.rights.empty()) return config;
    if (config.model != Model::goncalves)
        throw Error("--right: a stereo pair's right image is for model goncalves (its disparity D); the model is " +
                    to_string(config.model));
    if (options.rights.size() != options.inputs.size())
        throw Error(fmt::format("--right names {} files for {} inputs: one right image or video per input expected",
                                options.rights.size(), options.inputs.size()));
    return config;
}

// What `read` makes of the right image or video of a stereo pair, its errors naming it.
template <class Read>
auto read_right(const std::string& right, const Read& read) {
    try {
        check_input_file(right);
        return read();
    } catch (const Error& error) {
        throw Error("--right " + right + ": " + error.what());
    }
}

// A video's frames, with those of its right video in step where it has one.
class StereoVideo {
public:
    StereoVideo(const std::string& input, const std::string& right) : left_(open_video(input)) {
        if (!left_.isOpened()) throw Error("neither an image (by its extension) nor a video that OpenCV can open");
        if (right.empty()) return;
        right_ = read_right(right, [&] {
            cv::VideoCapture video = open_video(right);
            if (!video.isOpened()) throw Error("not a video that OpenCV can open");
            return video;
        });
    }
    long declared_frames() { return std::lround(left_.get(cv::CAP_PROP_FRAME_COUNT)); }  // <= 0: unknown
    bool read(cv::Mat& left, cv::Mat& right, long frame) {
        if (!left_.read(left)) return false;
        if (right_.isOpened() && !right_.read(right))
            throw Error(fmt::format("the right video ends at frame {}, before the left one", frame));
        return true;
    }

private:
    cv::VideoCapture left_, right_;
};

class SaliencyRun {
public:
    explicit SaliencyRun(const SaliencyOptions& options)
        : options_(options), config_(load_saliency_config(options)),
          pipeline_(config_, options.backend.parsed(), options.backend.pipeline_options()), attention_(config_.goncalves),
          weights_(config_.goncalves.profiles[config_.goncalves.profile]) {
        notice_.show(pipeline_.notice());
    }

    void process(const std::string& input, const std::string& right) {
        try {
            check_input_file(input);
            if (has_image_extension(input)) process_image(input, right);
            else process_video(input, right);
        } catch (const Error& error) {
            throw Error(input + ": " + error.what());
        }
    }

private:
    std::vector<Fixation> fixate(const Maps& maps) const {
        return attend(maps.saliency, maps.input_size, options_.fixations, config_.fixations);
    }

    bool goncalves() const { return config_.model == Model::goncalves; }

    // The goncalves model's inputs: the fovea where attention left it, the right image if any.
    const Maps& process_fovea(const cv::Mat& image, const cv::Mat& right) {
        FoveaInputs inputs = attention_.inputs(weights_);
        inputs.right = right;
        return pipeline_.process(image, inputs);
    }

    void process_image(const std::string& input, const std::string& right) {
        const cv::Mat image = read_image(input);
        pipeline_.reset();  // images are independent of each other
        attention_.reset();
        if (goncalves()) {
            const cv::Mat right_image = right.empty() ? cv::Mat() : read_right(right, [&] { return read_image(right); });
            process_fovea_image(input, image, right_image);
            return;
        }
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

    // The maps of the fovea at the image centre; then --fixations shifts of attention over the
    // still image, each fixating the region of interest of the fovea the one before placed.
    void process_fovea_image(const std::string& input, const cv::Mat& image, const cv::Mat& right) {
        const Maps& maps = process_fovea(image, right);
        notice_.show(pipeline_.notice());
        const fs::path folder = make_output_folder(options_.out, input);
        write_fovea_maps(maps.fovea, [&](const std::string& name) { return output_path(folder, name + ".tiff"); });
        // S less its minimum: E and T add a constant to every cell not yet visited, which would
        // leave the colours of the heat map (0 … peak) with little range.
        double low = 0;
        cv::minMaxLoc(maps.fovea.S, &low);
        const cv::Mat picture = fovea_picture(maps.fovea, cv::Mat(maps.fovea.S - low));
        std::vector<FoveaFixation> fixations;
        for (int k = 0; k < options_.fixations; ++k)
            fixations.push_back(attention_.attend(k == 0 ? maps.fovea : process_fovea(image, right).fovea));
        write_image(output_path(folder, "heatmap.png"), render_heatmap(image, picture, as_fixations(fixations)));
        print(describe_fovea_frame(input, 0, maps, fixations));
    }

    // S, and D where a right image came: the float stacks of the fovea.
    template <class Path>
    void write_fovea_maps(const FoveaMaps& f, const Path& path) const {
        write_image(path("salience"), f.S);
        if (!f.I2_right.empty()) write_image(path("disparity"), f.D);
    }

    Json describe_fovea_frame(const std::string& input, long frame, const Maps& maps, const std::vector<FoveaFixation>& fixations) const {
        return {{"input", input},
                {"frame", frame},
                {"width", maps.input_size.width},
                {"height", maps.input_size.height},
                {"model", "goncalves"},
                {"levels", config_.goncalves.levels},
                {"size", config_.goncalves.size},
                {"stereo", !maps.fovea.I2_right.empty()},
                {"fixations", describe_fixations(fixations)}};
    }

    // All frames go through the pipeline, as one sequence, so that surprise (and the goncalves
    // model's motion) compares each frame with the one before; --every only thins out the files
    // written.
    void process_video(const std::string& input, const std::string& right) {
        StereoVideo video(input, right);
        const long declared_frames = video.declared_frames();
        if (declared_frames <= 0)
            spdlog::warn("{}: the container declares no frame count, so a truncated video goes unnoticed", input);
        const fs::path folder = make_output_folder(options_.out, input);
        pipeline_.reset();
        attention_.reset();
        ProgressLine progress(fs::path(input).filename().string(), declared_frames);
        long frame = 0;
        for (cv::Mat image, right_image; video.read(image, right_image, frame); ++frame) {
            const bool write = frame % options_.every == 0;
            if (goncalves()) {
                // One shift of attention a frame: the next frame's fovea is centred on this one's region of interest.
                const Maps& maps = process_fovea(image, right_image);
                if (write) write_fovea_maps(maps.fovea, [&](const std::string& name) { return frame_file(folder, frame, name); });
                print(describe_fovea_frame(input, frame, maps, {attention_.attend(maps.fovea)}));
            } else {
                const Maps& maps = pipeline_.process(image);
                if (write) {
                    write_image(frame_file(folder, frame, "saliency"), maps.saliency);
                    write_image(frame_file(folder, frame, "surprise"), maps.surprise);
                }
                const auto peak = frame == 0 ? std::nullopt : std::optional(find_surprise_peak(maps));
                print(describe_frame(input, frame, maps, fixate(maps), peak));
            }
            notice_.show(pipeline_.notice());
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
    FoveaAttention attention_;  // model goncalves
    TaskWeights weights_;       // model goncalves: the profile goncalves.profile
    NoticeLine notice_;
};

void run_saliency(const SaliencyOptions& options) {
    SaliencyRun run(options);
    for (std::size_t i = 0; i < options.inputs.size(); ++i)
        run.process(options.inputs[i], options.rights.empty() ? std::string() : options.rights[i]);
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
        "With model goncalves (--config) the fovea's maps instead: an image's salience.tiff (S, float32, the "
        "levels' size x size cells stacked, level 0 on top), disparity.tiff (D, with --right) and heatmap.png (S "
        "less its minimum, each level over its window); a video's frame_NNNNNN_{salience,disparity}.tiff. Its JSON line has "
        "model, levels, size, stereo and fixations [{x, y, value, level}]: the regions of interest, --fixations "
        "shifts of attention over an image, one a video frame (the fovea follows them).\n"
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
    command->add_option("--right", options->rights,
                        "model goncalves: the right camera's image or video of each INPUT, in order (a rectified "
                        "stereo pair, the same size), for the disparity D")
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
