// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What `saccade demo --model goncalves` leaves in its output folder: timeline.jsonl (a line a
// frame, as it goes: the head, the fovea, the region chosen, the weights), and at the end
// summary.json, the annotated video (the fovea's levels drawn) and contact_sheet.png (the
// fixations where what was fixated changed).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "app/output_files.hpp"
#include "sim/fovea_demo.hpp"

namespace saccade::cli {

// A frame's timeline.jsonl line.
nlohmann::ordered_json to_json(const FoveaDemoRecord& record);

// The frame with the fovea's windows (level 0, the whole image, is not drawn), the fixation and a
// caption.
cv::Mat annotate_fovea(const cv::Mat& frame, const FoveaDemoRecord& record, const FoveaMaps& maps);

class FoveaDemoOutputs {
public:
    // Creates the folder; throws saccade::Error when it cannot be created or written.
    FoveaDemoOutputs(const std::filesystem::path& folder, double fps, double baseline);
    void add(const FoveaDemoRecord& record, const FoveaMaps& maps, const cv::Mat& frame);
    // Writes the summary and the contact sheet, and closes the video.
    void finish();
    // Runs `frames` (which adds the frames) and then finish(), also when `frames` throws.
    template <class Frames>
    void record(Frames frames) {
        run_then_finish(frames, [&] { finish(); });
    }
    const std::filesystem::path& video_path() const { return video_.path(); }

private:
    std::filesystem::path folder_;
    double baseline_;
    JsonLines timeline_;
    AnnotatedVideo video_;
    long frames_ = 0;
    std::string behaviour_;
    std::vector<glm::dvec3> fixations_;        // their directions
    std::map<std::string, long> fixated_;      // what, how often
    std::string last_fixated_;
    std::vector<cv::Mat> sheet_frames_;
    std::vector<std::string> sheet_captions_;
    bool finished_ = false;
};

}  // namespace saccade::cli
