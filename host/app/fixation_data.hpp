// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A folder of human fixations as `saccade eval` reads it (docs/evaluation.md): fixmaps/ (grey
// fixation-density images), fixpts/ (binary images with the fixated pixels set, or CSV files of
// 0-based `x,y` rows) or both, and optionally images/ (the stimuli, which give a CSV its size).
// Files are matched by stem.
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "saccade/fixation_metrics.hpp"

namespace saccade::cli {

struct FixationFolder {
    std::map<std::string, Fixations> images;  // by stem, in order
    bool points = false, density = false;     // which kinds it holds
    std::string describe() const;             // "points", "densities" or "points and densities"
};

// The files of `folder` that `keep` accepts, by stem; a stem given twice is an error naming both
// files. Hidden files are left out.
std::map<std::string, std::filesystem::path> files_by_stem(const std::filesystem::path& folder,
                                                          const std::function<bool(const std::filesystem::path&)>& keep);

// Throws saccade::Error naming the folder or file: no fixmaps/ nor fixpts/, a stem in one of them
// but not the other, an unreadable or empty file, a point outside its image, a CSV row that is
// not two numbers, a CSV whose image size is unknown (neither fixmaps/ nor images/ holds its stem).
FixationFolder load_fixation_folder(const std::filesystem::path& folder);

}  // namespace saccade::cli
