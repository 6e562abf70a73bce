// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a run of the goncalves model's fovea leaves in its output folder, `saccade run` on a video
// as `saccade demo --model goncalves` in the simulated world: timeline.jsonl (a line a frame, as
// it goes: the fovea, the region chosen, the weights), and at the end summary.json,
// timeline.png (the chosen region's S and level over the frames), the annotated video (the
// fovea's windows drawn) and contact_sheet.png (the fixations where what was fixated changed,
// or, where nothing says what, where the fixation's region of level 0 changed).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "app/output_files.hpp"
#include "saccade/attention/fovea_attention.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

struct FoveaFrameRecord {
    long frame = 0;
    Profile behaviour = Profile::monitor;
    cv::Point2f fovea_centre;  // input pixels
    TaskWeights weights;
    std::optional<FoveaFixation> fixation;  // the region chosen in this frame, if one was
    // Where the source knows them (the simulated world): what the fixation's ray meets, and its
    // direction in the world; their own keys (the head) for the line.
    std::string fixated;
    std::optional<glm::dvec3> direction;
    // Instead of a fixation: the region attended lies out of view, where the simulated world's
    // attentional map of the environment chose it (fixated and direction are its).
    bool visited_out_of_view = false;
    nlohmann::ordered_json extra = nlohmann::ordered_json::object();
    std::map<std::string, double> ms;  // per stage of the frame
};

// A frame's timeline.jsonl line.
nlohmann::ordered_json to_json(const FoveaFrameRecord& record);

// The frame with the fovea's windows (level 0, the whole image, is not drawn), the fixation and a
// caption.
cv::Mat annotate_fovea(const cv::Mat& frame, const FoveaFrameRecord& record, const std::vector<cv::Rect>& windows);

class FoveaRunOutputs {
public:
    // Creates the folder; throws saccade::Error when it cannot be created or written. `about`:
    // the run's own keys for summary.json (model, behaviour, the stereo baseline, …).
    FoveaRunOutputs(const std::filesystem::path& folder, double fps, nlohmann::ordered_json about);
    void add(const FoveaFrameRecord& record, const std::vector<cv::Rect>& windows, const cv::Mat& frame);
    // A key of the run's own for summary.json that the run learns as it goes (it replaces one of
    // `about` of that name).
    void note(const std::string& key, nlohmann::ordered_json value) { about_[key] = std::move(value); }
    // Writes the summary, the timeline plot and the contact sheet, and closes the video.
    void finish();
    // Runs `frames` (which adds the frames) and then finish(), also when `frames` throws.
    template <class Frames>
    void record(Frames frames) {
        run_then_finish(frames, [&] { finish(); });
    }
    const std::filesystem::path& video_path() const { return video_.path(); }

private:
    std::filesystem::path folder_;
    nlohmann::ordered_json about_;
    JsonLines timeline_;
    AnnotatedVideo video_;
    std::vector<FoveaFrameRecord> records_;
    std::vector<glm::dvec3> directions_;   // of the fixations, where known
    std::string last_fixated_;
    std::vector<cv::Mat> sheet_frames_;
    std::vector<std::string> sheet_captions_;
    bool finished_ = false;
};

}  // namespace saccade::cli
