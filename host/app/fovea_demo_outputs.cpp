// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/fovea_demo_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <opencv2/imgproc.hpp>

#include "app/build_info.hpp"
#include "app/cli_support.hpp"
#include "app/report/annotate.hpp"

namespace saccade::cli {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t contact_sheet_frames = 12;

Json weights_json(const TaskWeights& weights) {
    Json out;
    for (const auto& [name, member] : task_weight_names) out[std::string(name)] = weights.*member;
    return out;
}

double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// The angle between each fixation and the nearest one before it, the least of them: how close
// the run came to repeating itself (null with fewer than two fixations).
Json closest_fixations_deg(const std::vector<glm::dvec3>& directions) {
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < directions.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, std::acos(std::clamp(glm::dot(directions[i], directions[j]), -1.0, 1.0)));
    return directions.size() < 2 ? Json() : Json(degrees(closest));
}

}  // namespace

Json to_json(const FoveaDemoRecord& r) {
    Json fixation;  // null in a frame where no region was chosen
    if (r.fixation)
        fixation = {{"x", r.fixation->position.x},
                    {"y", r.fixation->position.y},
                    {"level", r.fixation->level},
                    {"saliency", r.fixation->saliency},
                    {"region", {{"x", r.fixation->region.x}, {"y", r.fixation->region.y}}},
                    {"fixated", r.fixated},
                    {"direction", {r.fixated_direction.x, r.fixated_direction.y, r.fixated_direction.z}}};
    return {{"frame", r.frame},
            {"time", r.time},
            {"behaviour", to_string(r.behaviour)},
            {"head", {{"pan", r.pan}, {"tilt", r.tilt}, {"still", r.head_still}}},
            {"fovea", {{"x", r.fovea_centre.x}, {"y", r.fovea_centre.y}}},
            {"fixation", fixation},
            {"weights", weights_json(r.weights)}};
}

cv::Mat annotate_fovea(const cv::Mat& frame, const FoveaDemoRecord& record, const FoveaMaps& maps) {
    cv::Mat out = frame.clone();
    for (std::size_t k = 1; k < maps.windows.size(); ++k)  // finer levels brighter
        cv::rectangle(out, maps.windows[k], cv::Scalar(0, 160 + 95.0 * k / maps.windows.size(), 255), 1, cv::LINE_AA);
    if (record.fixation) {
        const cv::Point at(cvRound(record.fixation->position.x), cvRound(record.fixation->position.y));
        cv::circle(out, at, 9, cv::Scalar(0, 255, 0), 2, cv::LINE_AA);
        cv::putText(out, record.fixated, at + cv::Point(12, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
    }
    const std::string caption = fmt::format("frame {}  {}  pan {:+.2f} tilt {:+.2f}{}", record.frame, to_string(record.behaviour),
                                            record.pan, record.tilt, record.head_still ? "" : "  (turning)");
    cv::putText(out, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(out, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    return out;
}

FoveaDemoOutputs::FoveaDemoOutputs(const std::filesystem::path& folder, double fps, double baseline)
    : folder_(make_output_folder(folder)), baseline_(baseline), timeline_(folder, "timeline.jsonl"), video_(folder, fps) {}

void FoveaDemoOutputs::add(const FoveaDemoRecord& record, const FoveaMaps& maps, const cv::Mat& frame) {
    timeline_.add(to_json(record));
    const cv::Mat annotated = annotate_fovea(frame, record, maps);
    video_.write(annotated);
    ++frames_;
    behaviour_ = to_string(record.behaviour);
    if (!record.fixation) return;
    const bool changed = fixations_.empty() || record.fixated != last_fixated_;
    last_fixated_ = record.fixated;
    ++fixated_[record.fixated];
    fixations_.push_back(record.fixated_direction);
    if (changed && sheet_frames_.size() < contact_sheet_frames) {
        sheet_frames_.push_back(annotated);
        sheet_captions_.push_back(fmt::format("fixation {}, frame {}: {}", fixations_.size(), record.frame, record.fixated));
    }
}

void FoveaDemoOutputs::finish() {
    if (finished_) return;
    finished_ = true;
    video_.release();
    timeline_.close();
    write_json(output_path(folder_, "summary.json"), {{"saccade", build_json()},
                                                      {"model", "goncalves"},
                                                      {"behaviour", behaviour_},
                                                      {"stereo_baseline_m", baseline_},
                                                      {"frames", frames_},
                                                      {"fixations", fixations_.size()},
                                                      {"fixated", fixated_},
                                                      {"closest_fixations_deg", closest_fixations_deg(fixations_)}});
    write_picture(output_path(folder_, "contact_sheet.png"), contact_sheet(sheet_frames_, sheet_captions_));
}

}  // namespace saccade::cli
