// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where and how `saccade saliency` writes the maps of an input: one folder per input with every
// map (DIR/<stem>/saliency.tiff, conspicuity_*.tiff, frame_NNNNNN_*.tiff), or with --flat one file
// per input (DIR/<stem>.<ext>, a video's DIR/<stem>_NNNNNN.<ext>) holding its main map only, the
// way benchmarks and pysaliency read them. The main map is post-processed (blur, centre bias) as
// asked; --size input brings every map to the input's size.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include <opencv2/core.hpp>

#include "app/map_files.hpp"
#include "saccade/postprocess.hpp"

namespace saccade::cli {

struct MapOutputOptions {
    bool flat = false;
    bool input_size = false;  // --size input; else the map's own size
    MapFormat format = MapFormat::tiff;
    Postprocess steps;        // for the main map
};

class MapWriter {
public:
    // Creates the output folder; throws saccade::Error when it cannot.
    MapWriter(const std::filesystem::path& out, const MapOutputOptions& options);

    // Counts an input among this run's: one whose stem another input of the run already has is
    // refused, since their files would overwrite each other, and so is a stem that would name a
    // file outside the folder. Gives the input's stem.
    std::string claim(const std::filesystem::path& input);
    // Starts the files of an input: claims it, and makes its folder (not with --flat) if missing.
    void begin(const std::filesystem::path& input);
    // The input's folder for files other than maps (heatmap.png); not with --flat.
    std::filesystem::path folder() const { return folder_; }

    // How a map reaches the input's size.
    using ToInput = std::function<cv::Mat(const cv::Mat&)>;
    // The input's main map (`name`: "saliency", …), of a video frame or, frame < 0, of an image.
    void main_map(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const;
    // Another of its maps (conspicuity, surprise): not written with --flat.
    void other_map(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const;

    const MapOutputOptions& options() const { return options_; }

private:
    void write(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const;

    std::filesystem::path out_;
    MapOutputOptions options_;
    std::map<std::string, std::filesystem::path> stems_;  // stem → the input that has it
    std::string stem_;
    std::filesystem::path folder_;
};

}  // namespace saccade::cli
