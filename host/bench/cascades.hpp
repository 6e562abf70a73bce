#pragma once
// The Haar cascades the bench searches for, as Debian's opencv-data installs them. People walk
// through vtest.avi, so the full body comes first: the one-target rows and the controller's task
// search for it; a face is rarely found there, which the detection rows' found share shows.
#include <array>
#include <filesystem>

namespace saccade::cli {

inline constexpr std::array bench_cascade_names{"haarcascade_fullbody.xml", "haarcascade_upperbody.xml",
                                                "haarcascade_frontalface_default.xml"};

inline std::filesystem::path bench_cascade(std::size_t index) {
    return std::filesystem::path("/usr/share/opencv4/haarcascades") / bench_cascade_names.at(index);
}

}  // namespace saccade::cli
