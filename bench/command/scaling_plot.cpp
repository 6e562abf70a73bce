// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/scaling_plot.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include <opencv2/imgproc.hpp>

#include "app/report/plot_axes.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

struct Point {
    double x, ms;
    std::string label;  // under the x axis
};

// One panel: its title, and per backend the points of its rows.
struct Panel {
    std::string title, x_title;
    std::map<std::string, std::vector<Point>> lines;
};

// "1280x720" → its pixel count in megapixels.
double megapixels(const std::string& size) {
    const auto x = size.find('x');
    return std::stod(size.substr(0, x)) * std::stod(size.substr(x + 1)) / 1e6;
}

// "batch of 8 streams" → 8; nullopt for any other task.
std::optional<double> batch_streams(const std::string& task) {
    constexpr std::string_view prefix = "batch of ";
    if (task.rfind(prefix, 0) != 0) return std::nullopt;
    return std::stod(task.substr(prefix.size()));
}

cv::Scalar backend_colour(const std::string& backend) {
    return backend == "cpu" ? cv::Scalar(180, 90, 20) : cv::Scalar(30, 60, 220);
}

// `text` centred on x, its baseline at y.
void draw_centred(cv::Mat& image, const std::string& text, int x, int y, double scale) {
    const int width = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, nullptr).width;
    draw_text(image, text, {x - width / 2, y}, scale);
}

// The decades around [lo, hi].
std::pair<double, double> decades(double lo, double hi) {
    return {std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi)))};
}

void draw_panel(cv::Mat& image, const Panel& panel, cv::Rect area, double ms_min, double ms_max) {
    double x_min = 1e300, x_max = 0;
    for (const auto& [backend, points] : panel.lines)
        for (const Point& p : points) {
            x_min = std::min(x_min, p.x);
            x_max = std::max(x_max, p.x);
        }
    // A little room either side, so that the first and last points are not on the frame.
    const PlotAxes axes{.area = area, .x_min = x_min / 1.25, .x_max = x_max * 1.25, .y_min = ms_min, .y_max = ms_max,
                        .log_x = true, .log_y = true};
    cv::rectangle(image, area, cv::Scalar(0, 0, 0), 1);
    std::vector<double> ticks;
    for (double ms = ms_min; ms <= ms_max * 1.001; ms *= 10) {
        ticks.push_back(ms);
        cv::line(image, {area.x, axes.y(ms)}, {area.br().x, axes.y(ms)}, cv::Scalar(225, 225, 225), 1);
    }
    draw_y_labels(image, axes, ticks, "%g");
    draw_text(image, "ms", {area.x - 54, area.y - 10}, 0.4);
    draw_text(image, panel.title, {area.x + 20, area.y - 10}, 0.5);
    draw_centred(image, panel.x_title, area.x + area.width / 2, area.br().y + 40, 0.45);
    int legend_x = area.br().x - 170;
    for (const auto& [backend, points] : panel.lines) {
        std::vector<cv::Point> line;
        for (const Point& p : points) {
            line.emplace_back(axes.x(p.x), axes.y(p.ms));
            cv::circle(image, line.back(), 4, backend_colour(backend), cv::FILLED, cv::LINE_AA);
            draw_centred(image, p.label, line.back().x, area.br().y + 18, 0.4);
        }
        cv::polylines(image, line, false, backend_colour(backend), 2, cv::LINE_AA);
        draw_legend_entry(image, {legend_x, area.y + 20}, backend_colour(backend), backend);
        legend_x += 85;
    }
}

}  // namespace

cv::Mat plot_scaling(const std::vector<TimingRow>& rows, cv::Size size) {
    Panel sizes{"maps: ms per frame", "frame size (both axes logarithmic)", {}};
    Panel batches{"batch: ms per call", "streams in one batch (both axes logarithmic)", {}};
    std::string footnote;
    for (const TimingRow& r : rows) {
        if (r.task == "scaling maps") {
            sizes.lines[r.backend].push_back({megapixels(r.size), r.median_ms, r.size + (r.note.empty() ? "" : "*")});
            if (!r.note.empty()) footnote = "* " + r.size + ": " + r.note;
        } else if (const auto streams = batch_streams(r.task)) {
            batches.lines[r.backend].push_back({*streams, r.median_ms, std::to_string(static_cast<int>(*streams))});
            batches.title = "batch of " + r.size + " frames: ms per call";
        }
    }
    if (sizes.lines.empty() && batches.lines.empty()) throw Error("bench: no scaling rows to plot (run with --scaling)");
    double ms_min = 1e300, ms_max = 0;
    for (const Panel* panel : {&sizes, &batches})
        for (const auto& [backend, points] : panel->lines)
            for (const Point& p : points) {
                ms_min = std::min(ms_min, p.ms);
                ms_max = std::max(ms_max, p.ms);
            }
    const auto [lo, hi] = decades(ms_min, ms_max);

    cv::Mat image(size, CV_8UC3, cv::Scalar::all(255));
    const int left = 70, gap = 90, right = 20, top = 40, bottom = 80;
    const int width = (size.width - left - gap - right) / 2;
    draw_panel(image, sizes, {left, top, width, size.height - top - bottom}, lo, hi);
    draw_panel(image, batches, {left + width + gap, top, width, size.height - top - bottom}, lo, hi);
    draw_text(image, footnote, {left, size.height - 12}, 0.4);
    return image;
}

}  // namespace saccade::cli
