// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a run of the controller leaves in its output folder: timeline.jsonl (a line a frame, as it
// goes), and at the end summary.json, timeline.png (the paper's Fig. 8), the annotated video and
// contact_sheet.png (the frames where the state changed, as in Figs. 6–7). finish() is also
// called when a run stops on an error, so that what was written is complete and readable.
#include <filesystem>
#include <string>
#include <vector>

#include "app/output_files.hpp"
#include "saccade/attention/frame_record.hpp"

namespace saccade::cli {

class RunOutputs {
public:
    // Creates the folder; throws saccade::Error when it cannot be created or written.
    RunOutputs(const std::filesystem::path& folder, double threshold_bits, double fps);
    // Appends one frame: its JSONL line and its annotated picture in the video.
    void add(const FrameRecord& record, const cv::Mat& frame);
    // Writes the summary, the timeline plot and the contact sheet, and closes the video.
    void finish(const std::vector<std::string>& targets_reached);
    // Runs `frames` (which adds the frames) and then finish(reached()), also when `frames` throws:
    // what was written is then complete and readable, and the error goes on.
    template <class Frames, class Reached>
    void record(Frames frames, Reached reached) {
        run_then_finish(frames, [&] { finish(reached()); });
    }
    const std::filesystem::path& video_path() const { return video_.path(); }

private:
    std::filesystem::path folder_;
    double threshold_bits_;
    JsonLines timeline_;
    AnnotatedVideo video_;
    std::vector<FrameRecord> records_;
    std::vector<cv::Mat> transition_frames_;
    std::vector<std::string> transition_captions_;
    cv::Mat annotated_;
    bool finished_ = false;
};

}  // namespace saccade::cli
