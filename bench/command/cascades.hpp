// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Haar cascades the bench searches for, as Debian's opencv-data installs them. People walk
// through vtest.avi, so the full body comes first: the one-target rows and the controller's task
// search for it; a face is rarely found there, which the detection rows' found share shows.
#include <array>
#include <filesystem>
#include <memory>
#include <vector>

#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/cascade_detector.hpp"

namespace saccade::cli {

inline constexpr std::array bench_cascade_names{"haarcascade_fullbody.xml", "haarcascade_upperbody.xml",
                                                "haarcascade_frontalface_default.xml"};

inline std::filesystem::path bench_cascade(std::size_t index) {
    return std::filesystem::path("/usr/share/opencv4/haarcascades") / bench_cascade_names.at(index);
}

// The task of the bench's controller: the first cascade's target.
inline std::vector<TaskTarget> bench_task() {
    return {{.name = "person", .detector = std::make_shared<CascadeDetector>(CascadeDetectorConfig{.cascade = bench_cascade(0)})}};
}

}  // namespace saccade::cli
