// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/fovea_run_outputs.hpp"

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
#include "app/report/plot_axes.hpp"

namespace saccade::cli {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t contact_sheet_frames = 12;

Json weights_json(const TaskWeights& weights) {
    Json out;
    for (const auto& [name, member] : task_weight_names) out[std::string(name)] = weights.*member;
    return out;
}

// The least angle between a fixation and an earlier one: how close the run came to repeating
// itself (null with fewer than two directions).
Json closest_fixations_deg(const std::vector<glm::dvec3>& directions) {
    double closest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < directions.size(); ++i)
        for (std::size_t j = 0; j < i; ++j) closest = std::min(closest, std::acos(std::clamp(glm::dot(directions[i], directions[j]), -1.0, 1.0)));
    return directions.size() < 2 ? Json() : Json(closest * 180.0 / std::numbers::pi);
}

// What a fixation landed on, as the contact sheet and the summary count it.
std::string what_of(const FoveaFrameRecord& r) {
    return r.fixated.empty() ? fmt::format("region ({}, {})", r.fixation->region.x, r.fixation->region.y) : r.fixated;
}

cv::Scalar level_colour(int level, int levels) {
    const double t = levels > 1 ? static_cast<double>(level) / (levels - 1) : 0.0;
    return cv::Scalar(200 * (1 - t), 120, 60 + 180 * t);
}

// S of each chosen region over the frames, its dot coloured by the fixation's level.
cv::Mat plot_fovea_timeline(const std::vector<FoveaFrameRecord>& records, cv::Size size = {1200, 420}) {
    cv::Mat image(size, CV_8UC3, cv::Scalar::all(255));
    double high = 0;
    int levels = 1;
    for (const auto& r : records)
        if (r.fixation) high = std::max<double>(high, r.fixation->saliency), levels = std::max(levels, r.fixation->level + 1);
    const PlotAxes axes{.area = {70, 40, size.width - 100, size.height - 90},
                        .x_max = std::max<double>(1, static_cast<double>(records.size()) - 1),
                        .y_max = high > 0 ? 1.1 * high : 1};
    cv::rectangle(image, axes.area, cv::Scalar::all(0));
    draw_text(image, "S of the region of interest over the frames (goncalves)", {70, 25}, 0.55);
    draw_y_labels(image, axes, {0, axes.y_max / 2, axes.y_max}, "%.2f");
    draw_text(image, "frame", {axes.area.x + axes.area.width / 2, size.height - 20});
    draw_text(image, "0", {axes.area.x, axes.area.br().y + 18});
    draw_text(image, std::to_string(static_cast<long>(axes.x_max)), {axes.area.br().x - 20, axes.area.br().y + 18});
    std::optional<cv::Point> last;
    for (const auto& r : records) {
        if (!r.fixation) continue;
        const cv::Point at(axes.x(static_cast<double>(r.frame)), axes.y(r.fixation->saliency));
        if (last) cv::line(image, *last, at, cv::Scalar::all(170), 1, cv::LINE_AA);
        cv::circle(image, at, 3, level_colour(r.fixation->level, levels), cv::FILLED, cv::LINE_AA);
        last = at;
    }
    for (int k = 0; k < levels; ++k)
        draw_legend_entry(image, {axes.area.br().x - 110 * (levels - k), 28}, level_colour(k, levels), "level " + std::to_string(k));
    return image;
}

}  // namespace

Json to_json(const FoveaFrameRecord& r) {
    Json fixation;  // null in a frame where no region was chosen
    if (r.fixation) {
        fixation = {{"x", r.fixation->position.x},
                    {"y", r.fixation->position.y},
                    {"level", r.fixation->level},
                    {"saliency", r.fixation->saliency},
                    {"region", {{"x", r.fixation->region.x}, {"y", r.fixation->region.y}}}};
        if (!r.fixated.empty()) fixation["fixated"] = r.fixated;
        if (r.direction) fixation["direction"] = {r.direction->x, r.direction->y, r.direction->z};
    }
    Json line = {{"frame", r.frame}, {"behaviour", to_string(r.behaviour)}};
    for (const auto& [key, value] : r.extra.items()) line[key] = value;
    line["fovea"] = {{"x", r.fovea_centre.x}, {"y", r.fovea_centre.y}};
    line["fixation"] = fixation;
    line["weights"] = weights_json(r.weights);
    line["ms"] = r.ms;
    return line;
}

cv::Mat annotate_fovea(const cv::Mat& frame, const FoveaFrameRecord& record, const std::vector<cv::Rect>& windows) {
    cv::Mat out = frame.clone();
    for (std::size_t k = 1; k < windows.size(); ++k)  // finer levels brighter
        cv::rectangle(out, windows[k], cv::Scalar(0, 160 + 95.0 * k / windows.size(), 255), 1, cv::LINE_AA);
    if (record.fixation) {
        const cv::Point at(cvRound(record.fixation->position.x), cvRound(record.fixation->position.y));
        cv::circle(out, at, 9, cv::Scalar(0, 255, 0), 2, cv::LINE_AA);
        cv::putText(out, what_of(record), at + cv::Point(12, -8), cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
    }
    const std::string caption = fmt::format("frame {}  {}", record.frame, to_string(record.behaviour));
    cv::putText(out, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(out, caption, {8, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    return out;
}

FoveaRunOutputs::FoveaRunOutputs(const std::filesystem::path& folder, double fps, Json about)
    : folder_(make_output_folder(folder)), about_(std::move(about)), timeline_(folder, "timeline.jsonl"), video_(folder, fps) {}

void FoveaRunOutputs::add(const FoveaFrameRecord& record, const std::vector<cv::Rect>& windows, const cv::Mat& frame) {
    timeline_.add(to_json(record));
    const cv::Mat annotated = annotate_fovea(frame, record, windows);
    video_.write(annotated);
    records_.push_back(record);
    if (record.direction && (record.fixation || record.visited_out_of_view)) directions_.push_back(*record.direction);
    if (!record.fixation) return;
    const std::string what = what_of(record);
    const bool changed = what != last_fixated_;
    last_fixated_ = what;
    if (changed && sheet_frames_.size() < contact_sheet_frames) {
        sheet_frames_.push_back(annotated);
        sheet_captions_.push_back(fmt::format("frame {}: {}, level {}", record.frame, what, record.fixation->level));
    }
}

void FoveaRunOutputs::finish() {
    if (finished_) return;
    finished_ = true;
    video_.release();
    timeline_.close();
    std::map<std::string, long> fixated;
    std::map<std::string, double> total_ms;
    long fixations = 0, out_of_view = 0;
    for (const FoveaFrameRecord& r : records_) {
        for (const auto& [stage, ms] : r.ms) total_ms[stage] += ms;
        if (!r.fixation && !r.visited_out_of_view) continue;
        ++(r.fixation ? fixations : out_of_view);
        if (!r.fixated.empty()) ++fixated[r.fixated];
    }
    Json summary = {{"saccade", build_json()}};
    for (const auto& [key, value] : about_.items()) summary[key] = value;
    summary["frames"] = records_.size();
    summary["fixations"] = fixations;
    summary["visits_out_of_view"] = out_of_view;
    if (!fixated.empty()) summary["fixated"] = fixated;
    if (!directions_.empty()) summary["closest_fixations_deg"] = closest_fixations_deg(directions_);
    Json timings = Json::object();  // mean milliseconds per frame of each stage
    for (const auto& [stage, ms] : total_ms) timings[stage] = ms / static_cast<double>(records_.size());
    summary["timings_ms"] = timings;
    write_json(output_path(folder_, "summary.json"), summary);
    write_picture(output_path(folder_, "timeline.png"), plot_fovea_timeline(records_));
    write_picture(output_path(folder_, "contact_sheet.png"), contact_sheet(sheet_frames_, sheet_captions_));
}

}  // namespace saccade::cli
