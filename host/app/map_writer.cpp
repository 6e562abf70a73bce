// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/map_writer.hpp"

#include <fmt/format.h>

#include "app/cli_support.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

namespace {

void make_folder(const fs::path& folder) {
    std::error_code error;
    fs::create_directories(folder, error);
    if (error) throw Error("cannot create the output folder " + folder.string() + ": " + error.message());
}

}  // namespace

MapWriter::MapWriter(const fs::path& out, const MapOutputOptions& options) : out_(out), options_(options) {
    validate(options_.steps);
    make_folder(out_);
}

std::string MapWriter::claim(const fs::path& input) {
    const std::string stem = input.stem().string();
    const auto [at, added] = stems_.emplace(stem, input);
    if (!added && at->second != input)
        throw Error(fmt::format("its stem '{}' is that of {}, whose files it would overwrite (rename one)", stem,
                                at->second.string()));
    output_path(out_, options_.flat ? stem + extension(options_.format) : stem);  // refuses a name that would leave the folder
    return stem;
}

void MapWriter::begin(const fs::path& input) {
    stem_ = claim(input);
    if (options_.flat) return;
    folder_ = output_path(out_, stem_);
    make_folder(folder_);
}

void MapWriter::main_map(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const {
    write(name, frame, postprocess(map, options_.steps), to_input);
}

void MapWriter::other_map(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const {
    if (!options_.flat) write(name, frame, map, to_input);
}

void MapWriter::write(const std::string& name, long frame, const cv::Mat& map, const ToInput& to_input) const {
    const std::string ext = extension(options_.format);
    const fs::path file = options_.flat ? output_path(out_, frame < 0 ? stem_ + ext : fmt::format("{}_{:06d}{}", stem_, frame, ext))
                                        : output_path(folder_, frame < 0 ? name + ext : fmt::format("frame_{:06d}_{}{}", frame, name, ext));
    write_map(file, options_.input_size ? to_input(map) : map, options_.format);
}

}  // namespace saccade::cli
