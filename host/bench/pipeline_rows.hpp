#pragma once
// saccade's own rows on one backend: the maps (saliency and surprise, upload and download
// included), each pass's device time where the backend measures it, and a whole controller step.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "bench/timing_row.hpp"
#include "saccade/pipeline.hpp"

namespace saccade::cli {

// Throws saccade::Error when the backend cannot run (no Vulkan device).
std::vector<TimingRow> pipeline_rows(Backend backend, const std::vector<cv::Mat>& frames, int warmup,
                                     const std::string& size);

}  // namespace saccade::cli
