// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The search arrays of the literature (Treisman's, as Itti & Koch 2000 draw them): a 7 × 5 grid
// of bars, one of which differs in colour, orientation or intensity, on black or on grey.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace saccade::test {

struct Bar {
    cv::Scalar colour;  // BGR
    double angle;       // degrees
};

struct Stimulus {
    std::string name;
    Bar distractor, singleton;
    cv::Scalar background;
};

inline const cv::Scalar black(0, 0, 0), grey(128, 128, 128);
inline const cv::Scalar red(0, 0, 255), green(0, 255, 0), white(255, 255, 255);

// Pure red and pure green are equally bright by I = (r + g + b)/3, and each differs from black
// (and from grey) alike: only the colour contrast with its neighbours tells the singleton apart.
inline const std::vector<Stimulus> stimuli{
    {"red among green on black", {green, 0}, {red, 0}, black},
    {"green among red on black", {red, 0}, {green, 0}, black},
    {"red among green on grey", {green, 0}, {red, 0}, grey},
    {"green among red on grey", {red, 0}, {green, 0}, grey},
    {"vertical among horizontal on black", {white, 0}, {white, 90}, black},
    {"vertical among horizontal on grey", {white, 0}, {white, 90}, grey},
    {"bright among dim on black", {{128, 128, 128}, 45}, {white, 45}, black},
    {"bright among dim on grey", {{180, 180, 180}, 45}, {white, 45}, grey},
};

struct SearchArray {
    cv::Mat image;
    cv::Point2f singleton;
    std::vector<cv::Point2f> bars;  // every bar's centre, the singleton's too

    // A fixation on the singleton: within 40 pixels of it (half the grid's spacing) and nearer to
    // it than to any other bar (the jitter brings bars as close as 64 pixels).
    bool on_singleton(cv::Point2f fixation) const {
        const double to_singleton = cv::norm(fixation - singleton);
        return to_singleton < 40.0 &&
               std::ranges::all_of(bars, [&](cv::Point2f bar) { return bar == singleton || cv::norm(fixation - bar) > to_singleton; });
    }
};

inline void draw_bar(cv::Mat& image, cv::Point2f centre, const Bar& bar) {
    cv::Point2f corners[4];
    cv::RotatedRect(centre, cv::Size2f(36, 10), static_cast<float>(bar.angle)).points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(image, polygon, bar.colour, cv::LINE_AA);
}

// A 7 × 5 grid of jittered bars in the middle of a 640×480 frame, one cell, chosen by the seed,
// holding the singleton.
inline SearchArray make_array(const Stimulus& stimulus, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> cell_x(0, 6), cell_y(0, 4);
    std::uniform_real_distribution<float> jitter(-8, 8);
    const cv::Point target(cell_x(random), cell_y(random));
    SearchArray array{cv::Mat(480, 640, CV_8UC3, stimulus.background), {}};
    for (int gy = 0; gy < 5; ++gy)
        for (int gx = 0; gx < 7; ++gx) {
            const cv::Point2f centre(80 + 80 * gx + jitter(random), 80 + 80 * gy + jitter(random));
            const bool is_target = cv::Point(gx, gy) == target;
            draw_bar(array.image, centre, is_target ? stimulus.singleton : stimulus.distractor);
            array.bars.push_back(centre);
            if (is_target) array.singleton = centre;
        }
    return array;
}

}  // namespace saccade::test
