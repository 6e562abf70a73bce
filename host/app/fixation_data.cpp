// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/fixation_data.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "app/input_file.hpp"
#include "app/map_files.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {
namespace fs = std::filesystem;

std::map<std::string, fs::path> files_by_stem(const fs::path& folder, const std::function<bool(const fs::path&)>& keep) {
    std::map<std::string, fs::path> files;
    for (const fs::path& path : files_in(folder, keep)) {
        const auto [at, added] = files.emplace(path.stem().string(), path);
        if (!added)
            throw Error(fmt::format("{} and {} have the same stem '{}': one file per stem expected", at->second.string(),
                                    path.string(), at->first));
    }
    return files;
}

namespace {

bool is_csv(const fs::path& path) { return path.extension() == ".csv" || path.extension() == ".CSV"; }
bool is_points_file(const fs::path& path) { return is_csv(path) || has_map_extension(path); }

// 0-based x,y rows; a first line that is not two numbers is a header.
std::vector<cv::Point> read_csv_points(const fs::path& file, cv::Size size) {
    check_input_file(file);
    std::ifstream in(file);
    std::vector<cv::Point> points;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        double x = 0, y = 0;
        std::string rest;
        if (!(row >> x >> y) || (row >> rest) || !std::isfinite(x) || !std::isfinite(y)) {
            if (number == 1) continue;
            throw Error(fmt::format("{}:{}: '{}' is not an x,y row", file.string(), number, line));
        }
        const cv::Point p(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)));
        if (!cv::Rect({0, 0}, size).contains(p))
            throw Error(fmt::format("{}:{}: the fixation ({}, {}) lies outside the {}×{} image", file.string(), number, x, y,
                                    size.width, size.height));
        points.push_back(p);
    }
    if (points.empty()) throw Error(file.string() + ": no fixation in it");
    return points;
}

cv::Size image_size(const fs::path& file) {
    try {
        const cv::Mat image = read_image(file);
        return image.size();
    } catch (const Error& error) {
        throw Error(file.string() + ": " + error.what());
    }
}

template <class Read>
auto reading(const fs::path& file, const Read& read) {
    try {
        return read();
    } catch (const Error& error) {
        const std::string message = error.what();
        throw Error(message.starts_with(file.string()) ? message : file.string() + ": " + message);
    }
}

}  // namespace

std::string FixationFolder::describe() const {
    return points && density ? "points and densities" : points ? "points" : "densities";
}

FixationFolder load_fixation_folder(const fs::path& folder) {
    std::error_code error;
    if (!fs::is_directory(folder, error)) throw Error(folder.string() + ": no such folder");
    const fs::path maps_folder = folder / "fixmaps", points_folder = folder / "fixpts", images_folder = folder / "images";
    const bool has_maps = fs::is_directory(maps_folder, error), has_points = fs::is_directory(points_folder, error);
    if (!has_maps && !has_points)
        throw Error(folder.string() + " holds neither fixmaps/ (fixation densities) nor fixpts/ (fixated points)");
    const auto maps = has_maps ? files_by_stem(maps_folder, has_map_extension) : std::map<std::string, fs::path>{};
    const auto points = has_points ? files_by_stem(points_folder, is_points_file) : std::map<std::string, fs::path>{};
    const auto images = fs::is_directory(images_folder, error) ? files_by_stem(images_folder, has_image_extension)
                                                               : std::map<std::string, fs::path>{};
    if (has_maps && has_points) {
        for (const auto& [stem, file] : maps)
            if (!points.contains(stem)) throw Error(fmt::format("{} has no fixpts/ file of its stem '{}'", file.string(), stem));
        for (const auto& [stem, file] : points)
            if (!maps.contains(stem)) throw Error(fmt::format("{} has no fixmaps/ file of its stem '{}'", file.string(), stem));
    }
    FixationFolder result;
    result.density = has_maps;
    result.points = has_points;
    for (const auto& [stem, file] : has_maps ? maps : points) {
        Fixations f;
        if (has_maps) {
            f.density = reading(file, [&file = file] { return read_map(file); });
            f.size = f.density.size();
        }
        if (has_points) {
            const fs::path& point_file = points.at(stem);
            if (is_csv(point_file)) {
                if (f.size.empty()) {
                    const auto image = images.find(stem);
                    if (image == images.end())
                        throw Error(fmt::format("{}: the size of its image is unknown: add fixmaps/{}.* or images/{}.*",
                                                point_file.string(), stem, stem));
                    f.size = image_size(image->second);
                }
                f.points = read_csv_points(point_file, f.size);
            } else {
                const cv::Mat binary = reading(point_file, [&] { return read_map(point_file); });
                if (!f.size.empty() && binary.size() != f.size)
                    throw Error(fmt::format("{} is not of the size of fixmaps/{}", point_file.string(), stem));
                f.size = binary.size();
                cv::findNonZero(binary > 0, f.points);
                if (f.points.empty()) throw Error(point_file.string() + ": no fixated pixel in it (all zero)");
            }
        }
        reading(file, [&] {
            validate(f);
            return 0;
        });
        result.images.emplace(stem, std::move(f));
    }
    if (result.images.empty()) throw Error(folder.string() + ": no fixation file in fixmaps/ or fixpts/");
    return result;
}

}  // namespace saccade::cli
