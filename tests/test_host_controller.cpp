// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The attention controller on synthetic scenes: ArUco markers on a grey image and attention maps
// with peaks where we put them, so that each frame's FOA, detection and transition is known.
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include "saccade/attention/aruco_detector.hpp"
#include "saccade/attention/cascade_detector.hpp"
#include "test_data.hpp"
#include <opencv2/videoio.hpp>
#include "saccade/attention/attention_controller.hpp"
#include "saccade/error.hpp"
#include "saccade/pipeline.hpp"

namespace saccade {
namespace {

const cv::Size input(640, 480);  // maps of 40×30: one map pixel is 16 input pixels

// A grey image with 80-pixel markers of DICT_4X4_50, each in a white quiet zone.
cv::Mat scene(const std::vector<std::pair<int, cv::Point>>& markers) {
    cv::Mat image(input, CV_8UC3, cv::Scalar::all(128));
    const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    for (const auto& [id, at] : markers) {
        image(cv::Rect(at.x - 16, at.y - 16, 112, 112)).setTo(cv::Scalar::all(255));
        cv::Mat marker;
        cv::aruco::drawMarker(dictionary, id, 80, marker);
        cv::cvtColor(marker, image(cv::Rect(at, cv::Size(80, 80))), cv::COLOR_GRAY2BGR);
    }
    return image;
}

// Maps whose surprise (and saliency) has blocks of 7×7 map pixels (112 input pixels: a marker
// with its quiet zone) centred on input points.
Maps maps_with_peaks(const std::vector<std::pair<cv::Point, float>>& peaks) {
    Maps maps;
    maps.input_size = input;
    maps.map_level = 4;
    maps.surprise = cv::Mat::zeros(30, 40, CV_32F);
    for (const auto& [at, value] : peaks) maps.surprise(cv::Rect(at.x / 16 - 3, at.y / 16 - 3, 7, 7)).setTo(value);
    maps.saliency = maps.surprise;
    return maps;
}

// A 0.1 m marker of DICT_4X4_50; with a camera its detections carry a 3-D position.
TaskTarget marker(int id, std::optional<PinholeCamera> camera = std::nullopt) {
    return {"marker " + std::to_string(id),
            std::make_shared<ArucoDetector>(ArucoDetectorConfig{.dictionary = "DICT_4X4_50", .marker_length = 0.1, .camera = camera}), id};
}

std::string names(const std::vector<TransitionEvent>& events) {
    std::string text;
    for (const TransitionEvent& e : events) text += (text.empty() ? "" : " ") + to_string(e.name);
    return text;
}

// Marker 7 at (400, 200), centre (440, 240); a brighter distractor peak at (120, 360).
const cv::Point at_7(400, 200), centre_7(440, 240), distractor(120, 360);

TEST(HostController, SearchesBottomUpThenFollowsAndOperatesOnTheTarget) {
    AttentionController controller(HostConfig{}, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{distractor, 1.0f}, {centre_7, 0.8f}});

    // The most salient region first: no marker there.
    Decision d = controller.step(frame, maps);
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(distractor));
    EXPECT_FALSE(d.detection);
    EXPECT_EQ(d.state, State::BU_s);
    // Inhibition of return: the next region is the marker's; found there (bt).
    d = controller.step(frame, maps);
    ASSERT_TRUE(d.foa && d.detection);
    EXPECT_TRUE(d.foa->contains(centre_7));
    EXPECT_EQ(names(d.transitions), "bt");
    // A new track: the KL of the first update from the tracker's prior, far above the threshold.
    EXPECT_TRUE(std::isfinite(d.uncertainty_bits));
    EXPECT_GT(d.uncertainty_bits, 1.0);

    // Top-down: the window around the marker, whatever the map says; t1 once certain.
    int frames = 0;
    for (; d.state == State::TD_s && frames < 60; ++frames) {
        d = controller.step(frame, maps_with_peaks({{distractor, 1.0f}}));
        ASSERT_TRUE(d.detection);
        EXPECT_TRUE(d.foa->contains(centre_7));
    }
    EXPECT_EQ(d.state, State::TD_o);
    EXPECT_EQ(names(d.transitions), "t1");
    EXPECT_LT(d.uncertainty_bits, 0.12);
    EXPECT_GT(frames, 1);

    d = controller.step(frame, maps, {.operation_done = true});
    EXPECT_EQ(names(d.transitions), "t2 b1");
    // Exploring: the robot looks at salient regions and detects nothing.
    d = controller.step(frame, maps, {.view_moved = true});
    EXPECT_EQ(d.state, State::BU_e);
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(distractor));
    EXPECT_FALSE(d.detection);
}

TEST(HostController, KeepsLookingAtTheLastRegionForLFramesThenSearches) {
    HostConfig config;
    config.switching.L = 2;
    AttentionController controller(config, {marker(7)});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}, {distractor, 0.5f}});
    EXPECT_EQ(names(controller.step(scene({{7, at_7}}), maps).transitions), "bt");
    const cv::Mat hidden = scene({});
    Decision d = controller.step(hidden, maps);
    const cv::Rect window = *d.foa;
    EXPECT_EQ(names(d.transitions), "tt");
    d = controller.step(hidden, maps);
    EXPECT_EQ(names(d.transitions), "tt");
    EXPECT_EQ(*d.foa, window);  // the last region, still
    d = controller.step(hidden, maps);
    EXPECT_EQ(names(d.transitions), "tb");
    // Bottom-up again, with a new track when the marker is back.
    d = controller.step(scene({{7, at_7}}), maps, {.view_moved = true});
    EXPECT_EQ(names(d.transitions), "bt");
    EXPECT_GT(d.uncertainty_bits, 1.0) << "a new track starts from the prior again";
}

// LS compares frames of one view: where the view moved, the bottom-up FOA comes from S.
TEST(HostController, TakesTheFoaFromSaliencyWhereTheViewMoved) {
    AttentionController controller(HostConfig{}, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}});
    Maps maps = maps_with_peaks({{distractor, 1.0f}});
    maps.saliency = maps_with_peaks({{centre_7, 1.0f}}).saliency;
    Decision d = controller.step(frame, maps);
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(distractor)) << "a still view: LS";
    d = controller.step(frame, maps, {.view_moved = true});
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(centre_7)) << "the view moved: S";
    EXPECT_EQ(names(d.transitions), "bt");
}

// In TD_o a loss of at most L frames keeps the window and the track; a longer one ends both (t2).
TEST(HostController, OperatesThroughAShortLossAndGivesUpALongOne) {
    HostConfig config;
    config.switching.L = 2;
    AttentionController controller(config, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}}), hidden = scene({});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    Decision d = controller.step(frame, maps);
    for (int i = 0; i < 60 && d.state == State::TD_s; ++i) d = controller.step(frame, maps);
    ASSERT_EQ(d.state, State::TD_o);
    const cv::Rect window = *d.foa;
    for (int lost = 1; lost <= 2; ++lost) {
        d = controller.step(hidden, maps);
        EXPECT_EQ(d.state, State::TD_o) << "lost for " << lost << " frames";
        EXPECT_TRUE(d.transitions.empty());
        EXPECT_EQ(*d.foa, window);
        EXPECT_TRUE(d.estimate) << "the track coasts";
    }
    d = controller.step(frame, maps);  // back: the same track goes on
    EXPECT_EQ(d.state, State::TD_o);
    ASSERT_TRUE(d.detection);
    EXPECT_TRUE(std::isfinite(d.uncertainty_bits));
    for (int lost = 1; lost <= 2; ++lost) EXPECT_TRUE(controller.step(hidden, maps).transitions.empty());
    d = controller.step(hidden, maps);
    EXPECT_EQ(names(d.transitions), "t2");
    EXPECT_EQ(d.state, State::BU_s);
    EXPECT_FALSE(d.estimate) << "the track ended with the operation";
}

TEST(HostController, HandsOverToTheNextTargetSeenInTheWindow) {
    HostConfig config;
    config.foa.margin = 1.5f;  // a window of four marker sides: room for the neighbour
    AttentionController controller(config, {marker(7), marker(3)});
    const cv::Point at_3(at_7.x + 100, at_7.y);  // inside marker 7's window [280, 600)
    const cv::Mat frame = scene({{7, at_7}, {3, at_3}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    EXPECT_EQ(names(controller.step(frame, maps).transitions), "bt");
    Decision d;
    for (int i = 0; i < 60 && controller.machine().state() == State::TD_s; ++i) d = controller.step(frame, maps);
    ASSERT_EQ(controller.machine().state(), State::TD_o);
    d = controller.step(frame, maps, {.operation_done = true});
    ASSERT_EQ(names(d.transitions), "t2 bt");
    EXPECT_EQ(d.transitions[1].target, 1u);
    // The next frame's window is around marker 3, whose track has begun.
    d = controller.step(frame, maps);
    ASSERT_TRUE(d.detection);
    EXPECT_TRUE(d.foa->contains(at_3 + cv::Point(40, 40)));
    EXPECT_LT(cv::norm(cv::Point(d.detection->box.tl() - at_3)), 3);
    EXPECT_TRUE(std::isfinite(d.uncertainty_bits));
}

// The paper's frame 45: after the operation the robot looks beside its target. The window stays
// where the target was, the current target is not looked for, and the next one that comes into
// the window is handed over to at the operation's end.
TEST(HostController, KeepsTheWindowWhileLookingBesideAndHandsOverToWhatComesIntoIt) {
    AttentionController controller(HostConfig{}, {marker(7), marker(3)});
    const cv::Mat frame = scene({{7, at_7}}), beside = scene({{7, at_7 - cv::Point(200, 0)}, {3, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    EXPECT_EQ(names(controller.step(frame, maps).transitions), "bt");
    Decision d;
    for (int i = 0; i < 60 && controller.machine().state() == State::TD_s; ++i) d = controller.step(frame, maps);
    ASSERT_EQ(controller.machine().state(), State::TD_o);
    const cv::Rect window = *d.foa;
    // The head starts to turn: marker 7 is still in its window, but not looked for.
    d = controller.step(frame, maps, {.view_moved = true, .looking_beside = true});
    EXPECT_EQ(*d.foa, window);
    EXPECT_FALSE(d.detection) << "the target is not looked for while the robot looks beside it";
    EXPECT_FALSE(d.next_detection);
    EXPECT_TRUE(d.transitions.empty());
    // Marker 7 has moved on; marker 3 comes to where it was. The window has not followed.
    d = controller.step(beside, maps, {.view_moved = true, .looking_beside = true});
    EXPECT_EQ(*d.foa, window);
    ASSERT_TRUE(d.next_detection) << "marker 3 came into the window";
    EXPECT_EQ(d.next_detection->identity, 3);
    EXPECT_EQ(d.state, State::TD_o) << "the operation is not done yet";
    d = controller.step(beside, maps, {.operation_done = true});
    ASSERT_EQ(names(d.transitions), "t2 bt");
    EXPECT_EQ(d.transitions[1].target, 1u);
    EXPECT_TRUE(d.estimate) << "marker 3's track has begun";
}

TEST(HostController, TracksIn3dWhereTheDetectorGivesDepth) {
    AttentionController controller(HostConfig{}, {marker(7, PinholeCamera{500, 500, 320, 240})});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    Decision d = controller.step(frame, maps);
    ASSERT_TRUE(d.detection && d.detection->position);
    EXPECT_NEAR((*d.detection->position)[2], 500 * 0.1 / 80, 0.02);  // f · side / pixels
    for (int i = 0; i < 60 && d.state == State::TD_s; ++i) d = controller.step(frame, maps);
    EXPECT_EQ(d.state, State::TD_o);
}

// With the camera's pose a 3-D detection is tracked in the task frame: here a camera 2 m along
// the task's x, turned so that its optical axis (z) points along the task's y.
TEST(HostController, TracksInTheTaskFrameWithTheCamerasPose) {
    AttentionController controller(HostConfig{}, {marker(7, PinholeCamera{500, 500, 320, 240})});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // camera x → task x, camera z → task y, camera y → −z
    pose.translation() = Eigen::Vector3d(2, 0, 1);
    const Decision d = controller.step(frame, maps, {.camera_pose = pose});
    ASSERT_TRUE(d.detection && d.detection->position && d.estimate);
    const cv::Vec3d& p = *d.detection->position;
    const Eigen::Vector3d expected = pose * Eigen::Vector3d(p[0], p[1], p[2]);
    EXPECT_LT((*d.estimate - expected).norm(), 1e-9);
    EXPECT_NEAR((*d.estimate)[1], p[2], 1e-9) << "the depth lies along the task's y";
}

// A track is in one frame: where the pose first comes (a world marker seen at last) the target's
// track starts again in the task frame, instead of fusing the camera's coordinates with the task's.
TEST(HostController, StartsTheTrackAgainWhereThePoseComes) {
    AttentionController controller(HostConfig{}, {marker(7, PinholeCamera{500, 500, 320, 240})});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    Decision d = controller.step(frame, maps);
    for (int i = 0; i < 5; ++i) d = controller.step(frame, maps);
    ASSERT_TRUE(d.detection && d.estimate);
    const double settled = d.uncertainty_bits;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(10, 0, 0);
    d = controller.step(frame, maps, {.camera_pose = pose});
    ASSERT_TRUE(d.detection && d.estimate);
    const cv::Vec3d& p = *d.detection->position;
    EXPECT_LT((*d.estimate - pose * Eigen::Vector3d(p[0], p[1], p[2])).norm(), 1e-9) << "at the measurement, not 10 m off";
    EXPECT_GT(d.uncertainty_bits, settled) << "a new track's first update";
}

TEST(HostController, RefusesBadInputBeforeActingOnIt) {
    EXPECT_THROW(AttentionController(HostConfig{}, {{"nothing", nullptr}}), Error);
    HostConfig bad;
    bad.foa.fraction = 0;
    EXPECT_THROW(AttentionController(bad, {}), Error);

    AttentionController controller(HostConfig{}, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    EXPECT_THROW(controller.step(frame, maps, {.new_task = std::vector{marker(3)}}), Error);  // not in BU_e
    EXPECT_EQ(controller.machine().frame(), 0);
    cv::Mat small;
    cv::resize(frame, small, {320, 240});
    EXPECT_THROW(controller.step(small, maps), Error);
    EXPECT_EQ(names(controller.step(frame, maps).transitions), "bt");  // and goes on as before
}

TEST(HostController, ANewTaskStartsTheSearchFromExploring) {
    AttentionController controller(HostConfig{});
    const cv::Mat frame = scene({{7, at_7}});
    const Maps maps = maps_with_peaks({{centre_7, 1.0f}});
    Decision d = controller.step(frame, maps);
    EXPECT_EQ(d.state, State::BU_e);
    EXPECT_FALSE(d.detection);
    d = controller.step(frame, maps, {.view_moved = true, .new_task = std::vector{marker(7)}});
    EXPECT_EQ(names(d.transitions), "b2");
    EXPECT_EQ(controller.task().size(), 1u);
    d = controller.step(frame, maps, {.view_moved = true});
    EXPECT_EQ(names(d.transitions), "bt");
}

// End to end with the library's pipeline: on a grey scene the marker is the salient region; on a
// first frame LS is zero everywhere, so the FOA comes from S and finds it at once.
TEST(HostController, FindsTheMarkerWithThePipelinesMaps) {
    Pipeline pipeline(Config{}, Backend::cpu);
    AttentionController controller(HostConfig{}, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}});
    const Decision d = controller.step(frame, pipeline.process(frame));
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(centre_7));
    EXPECT_EQ(names(d.transitions), "bt");
}

// Where LS has no peak of foa.surprise_floor bits nothing changed in view: the FOA comes from S.
TEST(HostController, TakesTheFoaFromSaliencyWhereNothingChanged) {
    HostConfig config;
    AttentionController controller(config, {marker(7)});
    const cv::Mat frame = scene({{7, at_7}});
    Maps maps = maps_with_peaks({{distractor, 0.5f * config.foa.surprise_floor}});
    maps.saliency = maps_with_peaks({{centre_7, 1.0f}}).saliency;
    Decision d = controller.step(frame, maps);
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(centre_7));
    config.foa.surprise_floor = 0.1f * config.foa.surprise_floor;
    AttentionController sensitive(config, {marker(7)});
    d = sensitive.step(frame, maps);
    ASSERT_TRUE(d.foa);
    EXPECT_TRUE(d.foa->contains(distractor)) << "above its floor, LS";
}

}  // namespace
}  // namespace saccade

namespace saccade {
namespace {

TEST(HostController, OwnsItsPipelineAndReportsFrameStagesAndTheEstimate) {
    cv::VideoCapture video(test::data_file("Megamind.avi").string());
    const auto face = std::make_shared<CascadeDetector>(CascadeDetectorConfig{
        .cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml", .min_size = 80});
    AttentionController controller(HostConfig{}, {{"face", face, 0}}, Pipeline(Config{}));
    cv::Mat frame;
    int estimated = 0, near = 0;
    for (long i = 0; i < 30 && video.read(frame); ++i) {
        const Decision d = controller.step(frame);
        EXPECT_EQ(d.frame, i);
        EXPECT_EQ(d.mode(), mode_of(d.state));
        EXPECT_TRUE(d.ms.contains("maps") && d.ms.contains("host"));
        if (d.detection && d.estimate) {
            // The image-plane track: x, y and scale of the box, near its centre but where the
            // face jumps (the filter then lags a frame or two).
            ASSERT_EQ(d.estimate->size(), 3);
            const cv::Point2d centre = (d.detection->box.tl() + d.detection->box.br()) * 0.5;
            near += cv::norm(cv::Point2d((*d.estimate)[0], (*d.estimate)[1]) - centre) < 0.25 * d.detection->box.width;
            ++estimated;
        }
    }
    EXPECT_GT(estimated, 10) << "the face was hardly tracked";
    EXPECT_GE(near, 0.8 * estimated);
    AttentionController without_pipeline(HostConfig{}, {{"face", face, 0}});
    EXPECT_THROW(without_pipeline.step(frame), Error);
}

}  // namespace
}  // namespace saccade
