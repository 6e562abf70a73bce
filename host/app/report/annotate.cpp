// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/report/annotate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <opencv2/imgproc.hpp>

#include "app/report/plot_axes.hpp"

namespace saccade {

namespace {

cv::Scalar state_colour(State state) {
    switch (state) {
        case State::BU_e: return {160, 160, 160};
        case State::BU_s: return {255, 170, 0};
        case State::TD_s: return {0, 190, 255};
        case State::TD_o: return {40, 200, 40};
    }
    return {0, 0, 0};
}

std::vector<cv::Point> regular_polygon(cv::Point centre, int points, double outer, double inner, double rotation) {
    std::vector<cv::Point> polygon;
    const int corners = inner > 0 ? 2 * points : points;
    for (int i = 0; i < corners; ++i) {
        const double r = (inner > 0 && i % 2) ? inner : outer;
        const double a = rotation + 2 * std::numbers::pi * i / corners;
        polygon.emplace_back(centre.x + cvRound(r * std::sin(a)), centre.y - cvRound(r * std::cos(a)));
    }
    return polygon;
}

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour) {
    cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(image, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

std::string bits_text(const std::optional<double>& bits) {
    if (!bits) return "no observation";
    if (!std::isfinite(*bits)) return "first view";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f bit", *bits);
    return buffer;
}

}  // namespace

void draw_state_marker(cv::Mat& image, State state, cv::Point centre, int size, const cv::Scalar& colour) {
    const int thickness = std::max(2, size / 8);
    switch (state) {
        case State::BU_s:
            cv::rectangle(image, cv::Rect(centre.x - size, centre.y - size, 2 * size, 2 * size), colour, thickness, cv::LINE_AA);
            break;
        case State::TD_s:
            cv::polylines(image, regular_polygon(centre, 4, size * 1.3, 0, 0), true, colour, thickness, cv::LINE_AA);
            break;
        case State::TD_o: cv::circle(image, centre, size, colour, thickness, cv::LINE_AA); break;
        case State::BU_e:
            cv::polylines(image, regular_polygon(centre, 5, size * 1.3, size * 0.55, 0), true, colour, thickness, cv::LINE_AA);
            break;
    }
}

void annotate(cv::Mat& frame, const FrameRecord& record) {
    if (record.foa) {
        const cv::Rect foa = *record.foa & cv::Rect(0, 0, frame.cols, frame.rows);
        cv::Mat inside = frame(foa).clone();
        frame *= 0.45;  // the FOA as a masked region: everything else dimmed
        inside.copyTo(frame(foa));
        cv::rectangle(frame, foa, state_colour(record.state), 1, cv::LINE_AA);
        draw_state_marker(frame, record.state, (foa.tl() + foa.br()) / 2, 12, state_colour(record.state));
    }
    for (const DetectionRecord& d : record.detections) {
        cv::rectangle(frame, d.box, cv::Scalar(0, 0, 255), 2, cv::LINE_AA);
        text(frame, "id " + std::to_string(d.identity), d.box.tl() + cv::Point(0, -4), 0.45, {255, 255, 255});
    }
    const std::string target = record.target ? "  target " + *record.target : "";
    text(frame, "frame " + std::to_string(record.frame) + "  " + to_string(record.state) + target, {8, 20}, 0.55,
         state_colour(record.state));
    text(frame, bits_text(record.uncertainty_bits), {8, 42}, 0.55, {255, 255, 255});
    if (!record.transitions.empty()) {
        std::string fired;
        for (const auto& t : record.transitions) fired += (fired.empty() ? "" : " ") + t.name;
        text(frame, fired, {8, 64}, 0.55, {0, 255, 255});
    }
}

cv::Mat plot_timeline(const std::vector<FrameRecord>& records, double threshold_bits, cv::Size size) {
    cv::Mat plot(size, CV_8UC3, cv::Scalar::all(255));
    const int left = 60, right = 20, top = 20, band = 26, bottom = 60;
    const cv::Rect area(left, top, size.width - left - right, size.height - top - bottom - band);
    const std::size_t n = std::max<std::size_t>(records.size(), 1);
    double highest = 10 * threshold_bits;
    for (const auto& r : records)
        if (r.uncertainty_bits && std::isfinite(*r.uncertainty_bits)) highest = std::max(highest, *r.uncertainty_bits);
    // Logarithmic, as the bits span decades: the rise to several bits after a first view, the
    // fall through the threshold and the operation a decade below it all show (values under
    // y_min sit on the axis).
    const double y_min = threshold_bits / 10, y_max = highest * 1.2;
    const PlotAxes axes{.area = area, .x_max = static_cast<double>(n), .y_min = y_min, .y_max = y_max, .log_y = true};

    // Operating intervals shaded, and the state band underneath.
    for (std::size_t i = 0; i < records.size(); ++i) {
        const int x0 = axes.x(static_cast<double>(i)), x1 = std::max(x0 + 1, axes.x(static_cast<double>(i + 1)));
        if (records[i].state == State::TD_o)
            cv::rectangle(plot, cv::Rect(x0, area.y, x1 - x0, area.height), cv::Scalar(215, 240, 215), cv::FILLED);
        cv::rectangle(plot, cv::Rect(x0, area.br().y + 4, x1 - x0, band - 8), state_colour(records[i].state), cv::FILLED);
    }
    cv::rectangle(plot, area, cv::Scalar(0, 0, 0), 1);
    for (int x = area.x; x < area.br().x; x += 12)  // the threshold, dashed
        cv::line(plot, {x, axes.y(threshold_bits)}, {std::min(x + 6, area.br().x), axes.y(threshold_bits)}, cv::Scalar(0, 0, 220), 1);
    char label[48];
    std::snprintf(label, sizeof label, "threshold %.2f bit", threshold_bits);
    draw_text(plot, label, {area.br().x - 170, axes.y(threshold_bits) - 5}, 0.45, cv::Scalar(0, 0, 220));

    // The uncertainty, broken where there is no observation.
    std::vector<cv::Point> run;
    auto flush = [&] {
        if (run.size() > 1) cv::polylines(plot, run, false, cv::Scalar(120, 40, 0), 2, cv::LINE_AA);
        if (run.size() == 1) cv::circle(plot, run[0], 2, cv::Scalar(120, 40, 0), cv::FILLED);
        run.clear();
    };
    for (std::size_t i = 0; i < records.size(); ++i) {
        const auto& bits = records[i].uncertainty_bits;
        if (!bits) {
            flush();
            continue;
        }
        run.emplace_back(axes.x(i + 0.5), axes.y(std::isfinite(*bits) ? *bits : y_max));
    }
    flush();

    // Transitions as ticks with their names; axes and a legend of the states.
    for (std::size_t i = 0; i < records.size(); ++i)
        for (std::size_t k = 0; k < records[i].transitions.size(); ++k) {
            const int x = axes.x(i + 0.5);
            cv::line(plot, {x, area.y}, {x, area.y + 6}, cv::Scalar(0, 0, 0), 1);
            draw_text(plot, records[i].transitions[k].name, {x + 2, area.y + 14 + 12 * static_cast<int>(k)}, 0.35);
        }
    std::vector<double> labels;
    for (double value = y_min; value <= y_max; value *= 10) labels.push_back(value);
    draw_y_labels(plot, axes, labels, "%.3g");
    draw_text(plot, "bit", {6, area.y + area.height / 2 + 24}, 0.4);
    const int legend_y = size.height - 14;
    draw_text(plot, "frame 0 .. " + std::to_string(records.size()), {area.x, legend_y});
    int x = area.x + 200;
    for (State s : {State::BU_e, State::BU_s, State::TD_s, State::TD_o}) {
        draw_legend_entry(plot, {x, legend_y}, state_colour(s), to_string(s));
        x += 90;
    }
    return plot;
}

cv::Mat contact_sheet(const std::vector<cv::Mat>& frames, const std::vector<std::string>& captions, int columns, int tile_width) {
    if (frames.empty()) return cv::Mat(40, tile_width, CV_8UC3, cv::Scalar::all(255));
    const int caption = 26;
    const int tile_height = cvRound(static_cast<double>(tile_width) * frames[0].rows / frames[0].cols);
    const int rows = (static_cast<int>(frames.size()) + columns - 1) / columns;
    cv::Mat sheet(rows * (tile_height + caption), std::min<int>(columns, frames.size()) * tile_width, CV_8UC3, cv::Scalar::all(255));
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const int r = static_cast<int>(i) / columns, c = static_cast<int>(i) % columns;
        const cv::Rect tile(c * tile_width, r * (tile_height + caption), tile_width, tile_height);
        cv::resize(frames[i], sheet(tile), tile.size(), 0, 0, cv::INTER_AREA);
        if (i < captions.size())
            cv::putText(sheet, captions[i], {tile.x + 4, tile.br().y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
                        cv::LINE_AA);
    }
    return sheet;
}

}  // namespace saccade
