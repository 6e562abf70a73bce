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

}  // namespace saccade
