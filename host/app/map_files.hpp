// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Saliency maps as files, the way benchmarks and pysaliency read them: float32 TIFF, 8-bit PNG
// scaled to the map's maximum, or NumPy's .npy (float32). Reading takes any of these and any
// 8-bit, 16-bit or float image OpenCV decodes.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace saccade::cli {

enum class MapFormat { tiff, png, npy };
MapFormat parse_map_format(const std::string& name);  // "tiff", "png", "npy"; saccade::Error otherwise
std::string extension(MapFormat format);              // ".tiff", ".png", ".npy"

// Writes a one-channel map; throws saccade::Error naming the file when it cannot.
void write_map(const std::filesystem::path& file, const cv::Mat& map, MapFormat format);

// Whether the extension is one read_map takes.
bool has_map_extension(const std::filesystem::path& file);

// A map file as CV_32F, one channel (colour images are made grey). Throws saccade::Error, naming
// what is wrong, for a file that is not a complete map: corrupt, truncated, empty, a .npy that is
// not a 2-D array of a real number type.
cv::Mat read_map(const std::filesystem::path& file);

}  // namespace saccade::cli
