// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "fovea_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "saccade/error.hpp"

namespace saccade {

namespace {

std::string describe(cv::Size size) { return std::to_string(size.width) + "×" + std::to_string(size.height); }

// side·(size/side)^t, t = k/(levels−1): the whole side at level 0, `size` at the last level.
int window_side(int side, int size, int level, int levels) {
    if (levels == 1) return side;
    const double t = static_cast<double>(level) / (levels - 1);
    return std::clamp(static_cast<int>(std::lround(side * std::pow(static_cast<double>(size) / side, t))), size, side);
}

int window_start(float centre, int window, int side) {
    return std::clamp(static_cast<int>(std::lround(centre - 0.5 * window)), 0, side - window);
}

// The middle pixel of cell i.
int cell_middle(int window_start, int window_side, int size, int i) {
    return (cell_start(window_start, window_side, size, i) + cell_start(window_start, window_side, size, i + 1) - 1) / 2;
}

void check_region_map(const cv::Mat& map, const char* name, int size, bool binary) {
    if (map.empty()) return;
    if (map.type() != CV_32F || map.rows != size || map.cols != size)
        throw Error(std::string("fovea input ") + name + " is " + describe(map.size()) + " " + cv::typeToString(map.type()) +
                    ": a " + describe({size, size}) + " CV_32F map (goncalves.size) expected");
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float v = map.at<float>(y, x);
            const bool ok = binary ? (v == 0.0f || v == 1.0f) : (v >= 0.0f && v <= 1.0f);
            if (!ok)
                throw Error(std::string("fovea input ") + name + "(" + std::to_string(x) + ", " + std::to_string(y) +
                            ") = " + std::to_string(v) + ": " + (binary ? "0 or 1 expected" : "a value in [0, 1] expected"));
        }
}

}  // namespace

int cell_start(int window_start, int window_side, int size, int i) { return window_start + i * window_side / size; }

int cell_index(int pixel, int side, int size) { return ((pixel + 1) * size + side - 1) / side - 1; }

cv::Rect cell_rect(const cv::Rect& window, int size, cv::Point cell) {
    const int x0 = cell_start(window.x, window.width, size, cell.x), y0 = cell_start(window.y, window.height, size, cell.y);
    return {x0, y0, cell_start(window.x, window.width, size, cell.x + 1) - x0, cell_start(window.y, window.height, size, cell.y + 1) - y0};
}

std::vector<cv::Rect> fovea_windows(cv::Size input, cv::Point2f centre, const GoncalvesConfig& config) {
    std::vector<cv::Rect> windows;
    for (int k = 0; k < config.levels; ++k) {
        const int w = window_side(input.width, config.size, k, config.levels);
        const int h = window_side(input.height, config.size, k, config.levels);
        windows.emplace_back(window_start(centre.x, w, input.width), window_start(centre.y, h, input.height), w, h);
    }
    return windows;
}

cv::Point2f cell_centre(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell) {
    const cv::Rect& w = windows[level];
    const auto middle = [size](int start, int side, int i) {
        return 0.5f * static_cast<float>(cell_start(start, side, size, i) + cell_start(start, side, size, i + 1) - 1);
    };
    return {middle(w.x, w.width, cell.x), middle(w.y, w.height, cell.y)};
}

cv::Point cell_holding(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell, int coarser) {
    const cv::Rect& w = windows[level];
    const cv::Rect& c = windows[coarser];
    return {cell_index(cell_middle(w.x, w.width, size, cell.x) - c.x, c.width, size),
            cell_index(cell_middle(w.y, w.height, size, cell.y) - c.y, c.height, size)};
}

cv::Point region_of(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell) {
    return cell_holding(windows, size, level, cell, 0);
}

cv::Point2f fovea_centre(const FoveaInputs& inputs, cv::Size input) {
    const cv::Point2f centre = inputs.centre.value_or(cv::Point2f(0.5f * input.width, 0.5f * input.height));
    if (!(centre.x >= 0 && centre.x < input.width && centre.y >= 0 && centre.y < input.height))
        throw Error("fovea centre (" + std::to_string(centre.x) + ", " + std::to_string(centre.y) + ") is outside the " +
                    describe(input) + " frame");
    return centre;
}

void check_right(const cv::Mat& right, const cv::Mat& frame) {
    if (right.size() != frame.size() || right.type() != frame.type())
        throw Error("fovea input right is " + describe(right.size()) + " " + cv::typeToString(right.type()) + ": the frame's " +
                    describe(frame.size()) + " " + cv::typeToString(frame.type()) + " expected (a rectified stereo pair)");
}

void check_inputs(const FoveaInputs& inputs, int size) {
    check_region_map(inputs.T, "T", size, false);
    check_region_map(inputs.E, "E", size, false);
    check_region_map(inputs.H, "H", size, true);
    check_region_map(inputs.W, "W", size, false);
    if (!inputs.weights) return;
    const TaskWeights& w = *inputs.weights;
    for (const float v : {w.D, w.I0, w.I1, w.I2, w.M, w.E, w.P, w.T, w.H})
        if (!(v >= 0 && std::isfinite(v))) throw Error("fovea input weights: " + std::to_string(v) + " is not a weight >= 0");
}

void expand_regions(const cv::Mat& regions, float fallback, const std::vector<cv::Rect>& windows, int size, cv::Mat& cells) {
    const int levels = static_cast<int>(windows.size());
    cells.create(levels * size, size, CV_32F);
    for (int k = 0; k < levels; ++k)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x)
                cells.at<float>(k * size + y, x) = regions.empty() ? fallback : regions.at<float>(region_of(windows, size, k, {x, y}));
}

void proximity(const std::vector<cv::Rect>& windows, int size, cv::Point2f centre, cv::Mat& P) {
    const cv::Rect& image = windows.front();
    float farthest = 0;
    for (const cv::Point2f corner : {cv::Point2f(0, 0), cv::Point2f(image.width - 1.0f, 0), cv::Point2f(0, image.height - 1.0f),
                                     cv::Point2f(image.width - 1.0f, image.height - 1.0f)})
        farthest = std::max(farthest, static_cast<float>(cv::norm(corner - centre)));
    const int levels = static_cast<int>(windows.size());
    P.create(levels * size, size, CV_32F);
    for (int k = 0; k < levels; ++k)
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float d = static_cast<float>(cv::norm(cell_centre(windows, size, k, {x, y}) - centre));
                P.at<float>(k * size + y, x) = farthest > 0 ? 1.0f - d / farthest : 1.0f;
            }
}

void prepare_fovea(const FoveaInputs& inputs, const GoncalvesConfig& config, cv::Size input, FoveaMaps& maps) {
    check_inputs(inputs, config.size);
    maps.size = config.size;
    maps.centre = fovea_centre(inputs, input);
    maps.windows = fovea_windows(input, maps.centre, config);
    proximity(maps.windows, config.size, maps.centre, maps.P);
    expand_regions(inputs.T, 1.0f, maps.windows, config.size, maps.T);
    expand_regions(inputs.E, 1.0f, maps.windows, config.size, maps.E);
    expand_regions(inputs.H, 0.0f, maps.windows, config.size, maps.H);
    expand_regions(inputs.W, 1.0f, maps.windows, config.size, maps.W);
}

}  // namespace saccade
