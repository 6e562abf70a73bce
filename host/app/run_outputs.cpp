// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/run_outputs.hpp"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "app/build_info.hpp"
#include "app/cli_support.hpp"
#include "app/output_files.hpp"
#include "app/report/annotate.hpp"
#include "app/report/frame_json.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t contact_sheet_frames = 12;

nlohmann::ordered_json summary(const std::vector<FrameRecord>& records, const std::vector<std::string>& targets_reached) {
    std::map<std::string, long> per_state{{"BU_e", 0}, {"BU_s", 0}, {"TD_s", 0}, {"TD_o", 0}};
    nlohmann::ordered_json transitions = nlohmann::ordered_json::array();
    std::map<std::string, double> total_ms;
    for (const FrameRecord& r : records) {
        ++per_state[to_string(r.state)];
        for (const auto& t : r.transitions)
            transitions.push_back({{"name", t.name}, {"frame", r.frame}, {"target", t.target ? nlohmann::ordered_json(*t.target) : nlohmann::ordered_json()}});
        for (const auto& [stage, ms] : r.ms) total_ms[stage] += ms;
    }
    nlohmann::ordered_json timings;  // mean milliseconds per frame of each stage
    for (const auto& [stage, ms] : total_ms) timings[stage] = records.empty() ? 0.0 : ms / static_cast<double>(records.size());
    return {{"saccade", build_json()},
            {"frames", records.size()},
            {"frames_per_state", per_state},
            {"transitions", transitions},
            {"targets_reached", targets_reached},
            {"timings_ms", timings}};
}

}  // namespace

RunOutputs::RunOutputs(const fs::path& folder, double threshold_bits, double fps)
    : folder_(make_output_folder(folder)), threshold_bits_(threshold_bits), timeline_(folder, "timeline.jsonl"),
      video_(folder, fps) {}

void RunOutputs::add(const FrameRecord& record, const cv::Mat& frame) {
    timeline_.add(to_json(record));
    frame.copyTo(annotated_);
    annotate(annotated_, record);
    video_.write(annotated_);
    // The frames where the state changed: tt keeps the state.
    const bool changed = std::ranges::any_of(record.transitions, [](const auto& t) { return t.name != "tt"; });
    if (changed && transition_frames_.size() < contact_sheet_frames) {
        transition_frames_.push_back(annotated_.clone());
        std::string caption = "frame " + std::to_string(record.frame) + ":";
        for (const auto& t : record.transitions) caption += " " + t.name;
        transition_captions_.push_back(caption + " -> " + to_string(record.state));
    }
    records_.push_back(record);
}

void RunOutputs::finish(const std::vector<std::string>& targets_reached) {
    if (finished_) return;
    finished_ = true;
    video_.release();
    timeline_.close();
    write_json(output_path(folder_, "summary.json"), summary(records_, targets_reached));
    write_picture(output_path(folder_, "timeline.png"), plot_timeline(records_, threshold_bits_));
    write_picture(output_path(folder_, "contact_sheet.png"), contact_sheet(transition_frames_, transition_captions_));
}

}  // namespace saccade::cli
