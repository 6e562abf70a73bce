// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstdint>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade {

// Checks a frame given to the pipeline and converts what can be converted to 8-bit BGR: grey,
// BGRA and their 16-bit forms. Throws saccade::Error with the reason for anything else, and for
// an empty frame or one smaller than the pyramid needs. `converted` is reused across frames;
// the returned Mat is either `frame` itself or `converted`.
// Also refused: a frame of more than max_frame_pixels().
const cv::Mat& as_bgr8(const cv::Mat& frame, const Config& config, cv::Mat& converted);

std::uint64_t physical_memory_bytes();

// The buffers of a frame (the float pyramid of I, RG and BY, the Gabor energy, the feature maps
// and their N(·)) take at most this many bytes per input pixel with the default configuration:
// for 1920×1080, 19.5 on the Vulkan device and 46.4 from malloc on the CPU
// (Faults.TheMapsOfAFrameTakeAtMostWorkingBytesPerPixel). max_frame_pixels() rests on it.
inline constexpr double working_bytes_per_pixel = 48;

}  // namespace saccade
