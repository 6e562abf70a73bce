// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// `saccade run` without its command line: the attention controller over the frames of a source,
// with its outputs (run_outputs.hpp) in the output folder. The program opens the source from
// --input; a test gives it a capture of its own (frame_source.hpp).
#include <string>

#include "app/cli_support.hpp"
#include "app/frame_source.hpp"

namespace saccade::cli {

struct RunOptions {
    std::string input, task, out, config_file;
    BackendOptions backend;
    long max_frames = 0;  // 0: all
    bool quiet = false;
};

// The configuration's model over the frames: model itti, the attention controller of the task
// (--task); model goncalves, the fovea following its own fixations (fovea_run_session.hpp).
// Throws saccade::Error for a bad task, configuration or output folder, for a frame that fails and
// for a source that ends early (a video that breaks off, a camera that stops delivering); the
// outputs of the frames before are then complete and readable.
void run_controller(const RunOptions& options, FrameSource source);

// The frames of `source` up to --max-frames, each given to `step` (its index, the frame, the
// milliseconds its decoding took), which gives the progress line's note; then, unless
// --max-frames stopped it first, the check that the source was complete.
using FrameStep = std::function<std::string(long index, const cv::Mat& frame, double decode_ms)>;
void for_each_frame(const RunOptions& options, FrameSource& source, const FrameStep& step);

}  // namespace saccade::cli
