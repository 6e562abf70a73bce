// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/saliency_run.hpp"

#include <cmath>
#include <optional>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/saliency.hpp>
#include <opencv2/videoio.hpp>
#include <spdlog/spdlog.h>

#include "app/fovea_outputs.hpp"
#include "app/frame_source.hpp"
#include "app/heatmap.hpp"
#include "app/input_file.hpp"
#include "app/output_files.hpp"
#include "saccade/attention/fovea_attention.hpp"
#include "saccade/saccade.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

using Json = nlohmann::ordered_json;  // keeps the keys in the documented order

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

Json describe_fixations(const std::vector<Fixation>& fixations) {
    Json list = Json::array();
    for (const Fixation& fixation : fixations)
        list.push_back({{"x", fixation.position.x}, {"y", fixation.position.y}, {"value", fixation.value}});
    return list;
}

Json describe_frame(const std::string& input, long frame, const Maps& maps, const std::vector<Fixation>& fixations,
                    const std::optional<SurprisePeak>& peak) {
    Json surprise_peak;  // null without a previous frame
    if (peak) surprise_peak = {{"x", peak->position.x}, {"y", peak->position.y}, {"bits", peak->bits}};
    return {{"input", input},
            {"frame", frame},
            {"width", maps.input_size.width},
            {"height", maps.input_size.height},
            {"map_width", maps.saliency.cols},
            {"map_height", maps.saliency.rows},
            {"fixations", describe_fixations(fixations)},
            {"surprise_peak", surprise_peak}};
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

// A video's or a camera's frames, with those of its right video in step where it has one.
class StereoVideo {
public:
    StereoVideo(const std::string& input, const std::string& right) {
        if (const auto index = camera_index(input)) {
            camera_ = true;
            left_ = open_camera(*index);
        } else {
            left_ = open_video(input);
            if (!left_.isOpened()) throw Error("neither an image (by its extension) nor a video that OpenCV can open");
        }
        if (right.empty()) return;
        right_ = read_right(right, [&] {
            cv::VideoCapture video = open_video(right);
            if (!video.isOpened()) throw Error("not a video that OpenCV can open");
            return video;
        });
    }
    bool camera() const { return camera_; }  // a camera has no end, and declares no frames
    long declared_frames() { return camera_ ? 0 : std::lround(left_.get(cv::CAP_PROP_FRAME_COUNT)); }  // <= 0: unknown
    bool read(cv::Mat& left, cv::Mat& right, long frame) {
        if (!left_.read(left) || left.empty()) return false;  // some camera drivers "read" empty images when the device goes away
        if (right_.isOpened() && !right_.read(right))
            throw Error(fmt::format("the right video ends at frame {}, before the left one", frame));
        return true;
    }

private:
    bool camera_ = false;
    cv::VideoCapture left_, right_;
};

}  // namespace

Config load_saliency_config(const SaliencyOptions& options, std::size_t inputs, std::size_t rights) {
    const Config config = options.config_file.empty() ? Config{} : load_config(options.config_file);
    if (!options.peer.empty() && options.peer != "spectral_residual")
        throw Error("--peer " + options.peer + " is unknown: spectral_residual expected");
    if (config.model == Model::goncalves && options.size == "input" && !options.flat)
        throw Error("--size input: model goncalves's saliency is a stack of fovea levels, not a map over the image; "
                    "--flat writes it over the image");
    if (rights == 0) return config;
    if (config.model != Model::goncalves)
        throw Error("--right: a stereo pair's right image is for model goncalves (its disparity D); the model is " +
                    to_string(config.model));
    if (rights != inputs)
        throw Error(fmt::format("--right names {} files for {} inputs: one right image or video per input expected", rights, inputs));
    return config;
}

std::vector<std::string> expand_folders(const std::vector<std::string>& inputs) {
    std::vector<std::string> files;
    for (const std::string& input : inputs) {
        std::error_code error;
        if (!fs::is_directory(input, error)) {
            files.push_back(input);
            continue;
        }
        const std::vector<fs::path> images = files_in(input, has_image_extension);
        if (images.empty()) throw Error(input + ": the folder holds no image (by extension)");
        for (const fs::path& image : images) files.push_back(image.string());
    }
    return files;
}

class SaliencyRun::Impl {
public:
    Impl(const SaliencyOptions& options, const Config& config, Emit emit)
        : options_(options), config_(config), emit_(std::move(emit)), attention_(config_.goncalves),
          weights_(config_.goncalves.profiles[config_.goncalves.profile]) {
        if (goncalves())
            fovea_.emplace(config_, options.backend.parsed(), options.backend.pipeline_options());
        else
            itti_.emplace(config_, options.backend.parsed(), options.backend.pipeline_options());
        notice_.show(notice());
    }

    // quiet: no progress line of the video's frames (a batch shows its own).
    void process(MapWriter& writer, const std::string& input, const std::string& right, bool quiet) {
        try {
            const bool camera = camera_index(input).has_value();
            if (!camera) check_input_file(input);
            writer.begin(input);
            if (!camera && has_image_extension(input)) process_image(writer, input, right);
            else process_video(writer, input, right, quiet);
        } catch (const Error& error) {
            throw_named(input, error);
        }
    }

private:
    // The error again, naming the input; a lost device stays a DeviceLost, which ends a batch.
    [[noreturn]] static void throw_named(const std::string& input, const Error& error) {
        const std::string message = input + ": " + error.what();
        if (dynamic_cast<const DeviceLost*>(&error)) throw DeviceLost(message);
        throw Error(message);
    }

    std::vector<Fixation> fixate(const cv::Mat& map, cv::Size input_size) const {
        return attend(map, input_size, options_.fixations, config_.fixations);
    }

    void emit(const Json& record) const { emit_(record.dump()); }
    bool goncalves() const { return config_.model == Model::goncalves; }
    bool peer() const { return !options_.peer.empty(); }
    const std::string& notice() const { return itti_ ? itti_->notice() : fovea_->notice(); }
    void reset() {
        if (itti_) itti_->reset();
        if (fovea_) fovea_->reset();
    }

    // The goncalves model's inputs: the fovea where attention left it, the right image if any.
    const FoveaMaps& process_fovea(const cv::Mat& image, const cv::Mat& right) {
        FoveaInputs inputs = attention_.inputs(weights_);
        inputs.right = right;
        return fovea_->process(image, inputs);
    }

    // OpenCV's spectral residual map (Hou & Zhang 2007) at the input's size.
    cv::Mat peer_map(const cv::Mat& image) {
        cv::Mat map;
        if (!spectral_residual_->computeSaliency(to_bgr8(image), map)) throw Error("OpenCV's spectral residual failed");
        return map;
    }

    void process_image(const MapWriter& writer, const std::string& input, const std::string& right) {
        const cv::Mat image = read_image(input);
        reset();  // images are independent of each other
        attention_.reset();
        if (peer()) return process_peer_image(writer, input, image);
        if (goncalves()) {
            const cv::Mat right_image = right.empty() ? cv::Mat() : read_right(right, [&] { return read_image(right); });
            return process_fovea_image(writer, input, image, right_image);
        }
        const Maps& maps = itti_->process(image);
        const std::vector<Fixation> fixations = attend(maps, maps.saliency, options_.fixations, config_.fixations);
        notice_.show(notice());
        const auto to_input = [&](const cv::Mat& map) { return to_input_size(map, maps); };
        writer.main_map("saliency", -1, maps.saliency, to_input);
        for (int f = 0; f < feature_count; ++f)
            writer.other_map("conspicuity_" + to_string(Feature(f)), -1, maps.conspicuity[f], to_input);
        write_heatmap(writer, image, maps.saliency, fixations);
        emit(describe_frame(input, 0, maps, fixations, std::nullopt));
    }

    void write_heatmap(const MapWriter& writer, const cv::Mat& image, const cv::Mat& map, const std::vector<Fixation>& fixations) const {
        if (!options_.flat) write_picture(output_path(writer.folder(), "heatmap.png"), render_heatmap(image, map, fixations));
    }

    static cv::Mat unchanged(const cv::Mat& map) { return map; }

    void process_peer_image(const MapWriter& writer, const std::string& input, const cv::Mat& image) {
        const cv::Mat map = peer_map(image);
        const std::vector<Fixation> fixations = fixate(map, image.size());
        writer.main_map("saliency", -1, map, unchanged);
        write_heatmap(writer, image, map, fixations);
        emit(describe_peer_frame(input, 0, map, fixations));
    }

    Json describe_peer_frame(const std::string& input, long frame, const cv::Mat& map, const std::vector<Fixation>& fixations) const {
        return {{"input", input},         {"frame", frame},       {"width", map.cols},
                {"height", map.rows},     {"map_width", map.cols}, {"map_height", map.rows},
                {"peer", options_.peer}, {"fixations", describe_fixations(fixations)}};
    }

    // The maps of the fovea at the image centre; then --fixations shifts of attention over the
    // still image, each fixating the region of interest of the fovea the one before placed.
    void process_fovea_image(const MapWriter& writer, const std::string& input, const cv::Mat& image, const cv::Mat& right) {
        const FoveaMaps& maps = process_fovea(image, right);
        notice_.show(notice());
        write_fovea_maps(writer, maps, -1);
        // S less its minimum: E and T add a constant to every cell not yet visited, which would
        // leave the colours of the heat map (0 … peak) with little range.
        double low = 0;
        cv::minMaxLoc(maps.S, &low);
        const cv::Mat picture = fovea_picture(maps, cv::Mat(maps.S - low));
        std::vector<FoveaFixation> fixations;
        for (int k = 0; k < options_.fixations; ++k)
            fixations.push_back(attention_.attend(k == 0 ? maps : process_fovea(image, right)));
        write_heatmap(writer, image, picture, as_fixations(fixations));
        emit(describe_fovea_frame(input, 0, maps, fixations));
    }

    // S, and D where a right image came: the float stacks of the fovea; with --flat, S over the
    // image (each level's cells over its window, the finer over the coarser).
    void write_fovea_maps(const MapWriter& writer, const FoveaMaps& f, long frame) const {
        if (options_.flat) return writer.main_map("fovea_saliency", frame, fovea_picture(f, f.S), unchanged);
        writer.main_map("fovea_saliency", frame, f.S, unchanged);
        if (!f.I2_right.empty()) writer.other_map("disparity", frame, f.D, unchanged);
    }

    Json describe_fovea_frame(const std::string& input, long frame, const FoveaMaps& maps, const std::vector<FoveaFixation>& fixations) const {
        return {{"input", input},
                {"frame", frame},
                {"width", maps.input_size.width},
                {"height", maps.input_size.height},
                {"model", "goncalves"},
                {"levels", config_.goncalves.levels},
                {"size", config_.goncalves.size},
                {"stereo", !maps.I2_right.empty()},
                {"fixations", cli::describe_fixations(fixations)}};
    }

    // All frames go through the pipeline, as one sequence, so that surprise (and the goncalves
    // model's motion) compares each frame with the one before; --every only thins out the files
    // written. A camera has no end: one that stops delivering is an error, as in `saccade run`.
    void process_video(const MapWriter& writer, const std::string& input, const std::string& right, bool quiet) {
        StereoVideo video(input, right);
        const long declared_frames = video.declared_frames();
        if (declared_frames <= 0 && !video.camera())
            spdlog::warn("{}: the container declares no frame count, so a truncated video goes unnoticed", input);
        reset();
        attention_.reset();
        ProgressLine progress(fs::path(input).filename().string(), declared_frames, quiet);
        long frame = 0;
        for (cv::Mat image, right_image; video.read(image, right_image, frame); ++frame) {
            const bool write = frame % options_.every == 0;
            if (peer()) {
                const cv::Mat map = peer_map(image);
                if (write) writer.main_map("saliency", frame, map, unchanged);
                emit(describe_peer_frame(input, frame, map, fixate(map, image.size())));
            } else if (goncalves()) {
                // One shift of attention a frame: the next frame's fovea is centred on this one's region of interest.
                const FoveaMaps& maps = process_fovea(image, right_image);
                if (write) write_fovea_maps(writer, maps, frame);
                emit(describe_fovea_frame(input, frame, maps, {attention_.attend(maps)}));
            } else {
                const Maps& maps = itti_->process(image);
                if (write) {
                    const auto to_input = [&](const cv::Mat& map) { return to_input_size(map, maps); };
                    writer.main_map("saliency", frame, maps.saliency, to_input);
                    writer.other_map("surprise", frame, maps.surprise, to_input);
                }
                const auto peak = frame == 0 ? std::nullopt : std::optional(find_surprise_peak(maps));
                emit(describe_frame(input, frame, maps, attend(maps, maps.saliency, options_.fixations, config_.fixations), peak));
            }
            notice_.show(notice());
            progress.show(frame + 1);
        }
        if (video.camera()) throw Error(fmt::format("the camera stopped delivering after {} frames", frame));
        if (frame == 0) throw Error("no frame of the video can be decoded");
        if (frame < declared_frames)
            throw Error(fmt::format("the video breaks off after {} of the {} frames its container declares "
                                    "(truncated or corrupt)", frame, declared_frames));
    }

    SaliencyOptions options_;
    Config config_;
    Emit emit_;
    std::optional<Pipeline> itti_;        // the configuration's model: one of the two
    std::optional<FoveaPipeline> fovea_;
    FoveaAttention attention_;  // model goncalves
    TaskWeights weights_;       // model goncalves: the profile goncalves.profile
    cv::Ptr<cv::saliency::StaticSaliencySpectralResidual> spectral_residual_ = cv::saliency::StaticSaliencySpectralResidual::create();
    NoticeLine notice_;
};


SaliencyRun::SaliencyRun(const SaliencyOptions& options, const Config& config, Emit emit)
    : impl_(std::make_unique<Impl>(options, config, std::move(emit))) {}

SaliencyRun::~SaliencyRun() = default;

void SaliencyRun::process(MapWriter& writer, const std::string& input, const std::string& right, bool quiet) {
    impl_->process(writer, input, right, quiet);
}

MapOutputOptions SaliencyOptions::outputs() const {
    return {.flat = flat, .input_size = size.empty() ? flat : size == "input", .format = parse_map_format(format), .steps = steps};
}

void add_saliency_options(CLI::App& command, SaliencyOptions& options) {
    command.add_option("INPUT", options.inputs,
                        "image or video files, folders of images, or camera:N (OpenCV's device N; stop it with Ctrl-C), "
                        "processed in order; images independently")
        ->type_name("INPUT|IMAGE_DIR|camera:N")
        ->required();
    command.add_option("--out", options.out, "the folder to write the maps into (created if missing)")
        ->type_name("DIR")
        ->required();
    add_backend_options(command, options.backend);
    command.add_option("--config", options.config_file, "a YAML configuration file (default: the built-in defaults)")
        ->type_name("FILE");
    command.add_option("--right", options.rights,
                        "model goncalves: the right camera's image or video of each INPUT, in order (a rectified "
                        "stereo pair, the same size), for the disparity D")
        ->type_name("FILE");
    command.add_option("--fixations", options.fixations, "how many fixations to attend on each saliency map (K >= 0)")
        ->type_name("K")
        ->check(at_least(0))
        ->capture_default_str();
    command.add_option("--every", options.every,
                        "write the files of every N-th video frame only, N >= 1 (every frame is still processed "
                        "and printed)")
        ->type_name("N")
        ->check(at_least(1))
        ->capture_default_str();
    command.add_flag("--flat", options.flat, "one map per input at DIR/<stem>.<ext> and nothing else");
    command.add_option("--size", options.size, "the maps' size: input or map (default: input with --flat, else map)")
        ->type_name("input|map")
        ->check(CLI::IsMember({"input", "map"}));
    command.add_option("--format", options.format, "the maps' file format: tiff, png or npy")
        ->type_name("FORMAT")
        ->check(CLI::IsMember({"tiff", "png", "npy"}))
        ->capture_default_str();
    add_postprocess_options(command, options.steps, "the saliency map");
    command.add_option("--peer", options.peer, "write a peer's map instead of saccade's: spectral_residual (OpenCV)")
        ->type_name("NAME");
    command.add_flag("--quiet", options.quiet, "no progress line on stderr");
}

}  // namespace saccade::cli
