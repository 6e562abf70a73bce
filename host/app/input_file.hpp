// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The checks the `saccade` program makes on an input file before the library sees its frames.
#include <filesystem>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>

namespace saccade::cli {

// Whether the extension names an image format OpenCV reads; any other file is tried as a video.
bool has_image_extension(const std::filesystem::path& path);

// The regular files of a folder that `keep` accepts, sorted by name; hidden files (".name") are
// left out. Throws saccade::Error when the folder cannot be listed.
std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder,
                                            const std::function<bool(const std::filesystem::path&)>& keep);

// Throws saccade::Error unless `path` is an existing, non-empty, readable regular file.
void check_input_file(const std::filesystem::path& path);

// Reads an image grey or colour, 8 or 16 bits, as stored: the library converts it. Unlike
// IMREAD_UNCHANGED this applies the EXIF orientation, so that positions refer to the upright image;
// an alpha channel is dropped (saliency has no use for it).
// Throws saccade::Error for a file that is not a complete image. OpenCV decodes a truncated JPEG
// or PNG with no more than a libjpeg/libpng warning, so their end markers are checked first.
cv::Mat read_image(const std::filesystem::path& path);

}  // namespace saccade::cli
