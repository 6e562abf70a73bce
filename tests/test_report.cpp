// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The reports: the JSONL record, the annotated frame, the timeline plot, the contact sheet.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "app/report/frame_json.hpp"
#include "app/report/annotate.hpp"

namespace saccade {
namespace {

TEST(FrameRecord, JsonHasEveryKeyInOrderWithNullsForWhatIsMissing) {
    FrameRecord record{.frame = 7, .state = State::TD_s, .foa = cv::Rect(10, 20, 30, 40), .target = "face"};
    record.detections.push_back({3, {12, 22, 8, 9}});
    record.uncertainty_bits = std::numeric_limits<double>::infinity();
    record.estimate = {1.5, -2.0, 0.25};
    record.view_moved = true;
    record.transitions = {{"bt", "face"}};
    record.ms = {{"maps", 4.5}};
    const auto json = to_json(record);
    std::vector<std::string> keys;
    for (const auto& [key, value] : json.items()) keys.push_back(key);
    EXPECT_EQ(keys, (std::vector<std::string>{"frame", "mode", "state", "foa", "target", "detections", "uncertainty_bits",
                                              "estimate", "view_moved", "transitions", "ms"}));
    EXPECT_EQ(json["mode"], "searching");
    EXPECT_EQ(json["state"], "TD_s");
    EXPECT_EQ(json["foa"]["w"], 30);
    EXPECT_EQ(json["detections"][0]["identity"], 3);
    EXPECT_TRUE(json["uncertainty_bits"].is_null()) << "JSON has no infinity";
    EXPECT_EQ(json["ms"]["maps"], 4.5);
    EXPECT_EQ(json["estimate"], nlohmann::ordered_json({1.5, -2.0, 0.25}));
    EXPECT_EQ(json["view_moved"], true);
    const auto bare = to_json(FrameRecord{});
    EXPECT_TRUE(bare["foa"].is_null());
    EXPECT_TRUE(bare["estimate"].is_null()) << "no track";
    EXPECT_EQ(bare["view_moved"], false);
    EXPECT_TRUE(bare["target"].is_null());
    EXPECT_EQ(bare["mode"], "exploring");
}

TEST(Annotate, DimsOutsideTheFoaAndKeepsItsInside) {
    cv::Mat frame(240, 320, CV_8UC3, cv::Scalar(200, 200, 200));
    FrameRecord record{.frame = 1, .state = State::BU_s, .foa = cv::Rect(100, 100, 120, 100)};
    annotate(frame, record);
    EXPECT_EQ(frame.at<cv::Vec3b>(200, 300), cv::Vec3b(90, 90, 90));
    EXPECT_EQ(frame.at<cv::Vec3b>(110, 110), cv::Vec3b(200, 200, 200));
}

TEST(Annotate, EachStateHasItsOwnMarker) {
    std::vector<cv::Mat> markers;
    for (State s : {State::BU_e, State::BU_s, State::TD_s, State::TD_o}) {
        cv::Mat canvas(60, 60, CV_8UC3, cv::Scalar::all(0));
        draw_state_marker(canvas, s, {30, 30}, 16, cv::Scalar::all(255));
        cv::cvtColor(canvas, canvas, cv::COLOR_BGR2GRAY);
        EXPECT_GT(cv::countNonZero(canvas), 40);
        markers.push_back(canvas);
    }
    for (std::size_t i = 0; i < markers.size(); ++i)
        for (std::size_t j = i + 1; j < markers.size(); ++j) EXPECT_GT(cv::norm(markers[i], markers[j], cv::NORM_L1), 1000);
}

TEST(PlotTimeline, ShadesOperatingFramesAndBandsTheStates) {
    std::vector<FrameRecord> records;
    for (long f = 0; f < 100; ++f) {
        FrameRecord r{.frame = f, .state = f < 30 ? State::BU_s : f < 60 ? State::TD_s : State::TD_o};
        if (f >= 30) r.uncertainty_bits = 1.0 / (f - 29);
        if (f == 30) r.transitions = {{"bt", "face"}};
        records.push_back(r);
    }
    const cv::Mat plot = plot_timeline(records, 0.12, {1000, 400});
    ASSERT_EQ(plot.size(), cv::Size(1000, 400));
    const int x_operating = 60 + (1000 - 80) * 80 / 100, x_searching = 60 + (1000 - 80) * 10 / 100;
    EXPECT_EQ(plot.at<cv::Vec3b>(40, x_operating), cv::Vec3b(215, 240, 215));
    EXPECT_EQ(plot.at<cv::Vec3b>(40, x_searching), cv::Vec3b(255, 255, 255));
    const int band_y = 400 - 60 - 26 + 13 + 1;
    EXPECT_NE(plot.at<cv::Vec3b>(band_y, x_operating), plot.at<cv::Vec3b>(band_y, x_searching));
    // The bits on a logarithmic axis: 1 → 0.1 bit (frames 30, 39) spans about as many rows as
    // 0.1 → 0.014 (frames 39, 99), where a linear one would give a tenth.
    const auto curve_row = [&](long frame) {
        const int x = 60 + cvRound((1000 - 80) * (frame + 0.5) / 100);
        int best = -1;
        double nearest = 1e9;
        for (int y = 20; y < 400 - 60 - 26; ++y) {
            const double d = cv::norm(cv::Vec3d(plot.at<cv::Vec3b>(y, x)) - cv::Vec3d(120, 40, 0));
            if (d < nearest) nearest = d, best = y;
        }
        return best;
    };
    const double decade = curve_row(39) - curve_row(30), next = curve_row(99) - curve_row(39);
    EXPECT_GT(decade, 50);
    EXPECT_NEAR(next / decade, std::log10(0.1 * 70), 0.15);
}

TEST(ContactSheet, LaysOutTheFramesInRows) {
    const std::vector<cv::Mat> frames(5, cv::Mat(480, 640, CV_8UC3, cv::Scalar(10, 20, 30)));
    const cv::Mat sheet = contact_sheet(frames, {"a", "b", "c", "d", "e"}, 3, 320);
    EXPECT_EQ(sheet.size(), cv::Size(960, 2 * (240 + 26)));
    EXPECT_EQ(sheet.at<cv::Vec3b>(100, 100), cv::Vec3b(10, 20, 30));
}

}  // namespace
}  // namespace saccade
