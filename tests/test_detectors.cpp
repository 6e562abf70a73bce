// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The detectors on real data: the frontal-face cascade on Megamind.avi, ArUco on a rendered marker.
#include <algorithm>
#include <iterator>
#include <fstream>
#include <tuple>

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/attention/aruco_detector.hpp"
#include "saccade/attention/cascade_detector.hpp"
#include "saccade/attention/foa.hpp"
#include "saccade/attention/host_config.hpp"
#include "saccade/error.hpp"
#include "test_data.hpp"

namespace saccade {
namespace {

const std::filesystem::path frontal_face = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

std::vector<cv::Mat> megamind_frames(int count, int step) {
    cv::VideoCapture video(test::data_file("Megamind.avi").string());
    std::vector<cv::Mat> frames;
    cv::Mat frame;
    for (int i = 0; static_cast<int>(frames.size()) < count && video.read(frame); ++i)
        if (i % step == 0) frames.push_back(frame.clone());
    EXPECT_EQ(static_cast<int>(frames.size()), count);
    return frames;
}

TEST(CascadeDetector, FindsTheFaceInMegamindInTheWholeImageAndInARegionAroundIt) {
    CascadeDetector detector({.cascade = frontal_face, .identity = 3});
    int whole = 0, in_region = 0;
    const auto frames = megamind_frames(12, 15);
    for (const cv::Mat& frame : frames) {
        const auto found = detector.detect(frame);
        if (found.empty()) continue;
        ++whole;
        EXPECT_EQ(found[0].identity, 3);
        // A region twice the face's size around it, as an FOA sized to the target would be.
        const cv::Rect face = found[0].box;
        const cv::Rect region(face.x - face.width / 2, face.y - face.height / 2, 2 * face.width, 2 * face.height);
        const auto again = detector.detect(frame, region);
        if (!again.empty() && (again[0].box & face).area() > face.area() / 2) ++in_region;
    }
    EXPECT_GE(whole, 9) << "of " << frames.size() << " frames";
    EXPECT_GE(in_region, 0.8 * whole);
}

// The people of vtest.avi (the benchmark's "search 1 target" rows): a person the whole-image
// search finds is found again in the top-down FOA around it, where it was: the two boxes'
// intersection is at least half their bounding box (not the same box: the windows of its group
// that stick out of the FOA are not searched). The FOA is
// searched with the whole image's windows inside it; searched as a crop of its own (upscaled by a
// power of the scale factor, as before), it found 51 of the 58 (88 %), some of them elsewhere.
TEST(CascadeDetector, FindsInTheTopDownFoaWhatTheWholeImageSearchFound) {
    CascadeDetector detector({.cascade = "/usr/share/opencv4/haarcascades/haarcascade_fullbody.xml"});
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    int whole = 0, in_foa = 0, same_place = 0;
    cv::Mat frame;
    for (int i = 0; i < 60 && video.read(frame); ++i) {
        cv::resize(frame, frame, {640, 480}, 0, 0, cv::INTER_AREA);
        const auto found = detector.detect(frame);
        if (found.empty()) continue;
        ++whole;
        const cv::Rect target = found.front().box;
        const auto again = detector.detect(frame, top_down_foa(target, frame.size(), FoaConfig{}));
        in_foa += again.empty() ? 0 : 1;
        same_place += std::ranges::any_of(again, [&](const Detection& d) {
                          return 2 * (d.box & target).area() >= (d.box | target).area();
                      }) ? 1 : 0;
    }
    EXPECT_GE(whole, 50) << "of 60 frames";
    EXPECT_GE(in_foa, 0.95 * whole) << in_foa << " of " << whole;
    EXPECT_GE(same_place, 0.95 * whole) << same_place << " of " << whole;
}

// With min_neighbors 0 the detector gives the raw windows: in a region they are the whole image's
// windows that lie inside it, on frames of vtest.avi and regions of several sizes, some at the
// image's border. (OpenCV's skip after a window its first stage rejects starts afresh at the
// crop's left edge and could make them differ there; on these regions it does not.)
TEST(CascadeDetector, SearchesTheWholeImagesWindowsInARegion) {
    CascadeDetector detector({.cascade = "/usr/share/opencv4/haarcascades/haarcascade_fullbody.xml", .min_neighbors = 0});
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    std::size_t inside = 0, found = 0, extra = 0;
    cv::Mat frame;
    for (int i = 0; i < 10 && video.read(frame); ++i) {
        cv::resize(frame, frame, {640, 480}, 0, 0, cv::INTER_AREA);
        std::vector<cv::Rect> whole;
        for (const Detection& d : detector.detect(frame)) whole.push_back(d.box);
        for (const cv::Rect region : {cv::Rect(101 + 7 * i, 33, 250, 300), cv::Rect(0, 150 + 5 * i, 640, 200), cv::Rect(455, 259, 185, 221)}) {
            std::vector<cv::Rect> expected;
            std::ranges::copy_if(whole, std::back_inserter(expected), [&](const cv::Rect& w) { return (w & region) == w; });
            std::vector<cv::Rect> got;
            for (const Detection& d : detector.detect(frame, region)) got.push_back(d.box);
            inside += expected.size();
            found += std::ranges::count_if(expected, [&](const cv::Rect& w) { return std::ranges::count(got, w) > 0; });
            extra += std::ranges::count_if(got, [&](const cv::Rect& g) { return std::ranges::count(expected, g) == 0; });
        }
    }
    ASSERT_GE(inside, 80u) << "windows inside the regions";
    EXPECT_EQ(found, inside);
    EXPECT_EQ(extra, 0u) << "windows the whole image's search does not have";
}

// OpenCV's cascade collects windows from parallel stripes, so their order varies from run to run;
// the detector's does not: surest first, then top to bottom and left to right.
TEST(CascadeDetector, GivesItsDetectionsSurestFirstInTheSameOrderEveryTime) {
    for (int min_neighbors : {0, 2}) {
        CascadeDetector detector({.cascade = "/usr/share/opencv4/haarcascades/haarcascade_fullbody.xml", .min_neighbors = min_neighbors});
        cv::VideoCapture video(test::data_file("vtest.avi").string());
        cv::Mat frame;
        ASSERT_TRUE(video.read(frame));
        const std::vector<Detection> first = detector.detect(frame);
        ASSERT_GE(first.size(), 2u) << "min_neighbors " << min_neighbors;
        const auto key = [](const Detection& d) { return std::make_tuple(-d.score, d.box.y, d.box.x, d.box.height, d.box.width); };
        EXPECT_TRUE(std::ranges::is_sorted(first, {}, key)) << "min_neighbors " << min_neighbors;
        for (int run = 0; run < 5; ++run) {
            const std::vector<Detection> again = detector.detect(frame);
            ASSERT_EQ(again.size(), first.size());
            for (std::size_t i = 0; i < first.size(); ++i) EXPECT_EQ(again[i].box, first[i].box) << "run " << run << ", detection " << i;
        }
    }
}

TEST(CascadeDetector, SearchesOnlyTheRegion) {
    CascadeDetector detector({.cascade = frontal_face});
    const cv::Mat frame = megamind_frames(2, 30)[1];
    const auto found = detector.detect(frame);
    ASSERT_FALSE(found.empty());
    const cv::Rect face = found[0].box;
    const cv::Rect elsewhere = face.x > frame.cols / 2 ? cv::Rect(0, 0, face.x - 1, frame.rows)
                                                       : cv::Rect(face.br().x + 1, 0, frame.cols - face.br().x - 1, frame.rows);
    for (const Detection& d : detector.detect(frame, elsewhere)) EXPECT_TRUE((d.box & elsewhere) == d.box);
    EXPECT_TRUE(detector.detect(frame, {frame.cols + 10, 0, 20, 20}).empty()) << "a region outside the image";
}

TEST(CascadeDetector, RefusesAMissingOrInvalidCascadeFile) {
    EXPECT_THROW(CascadeDetector({.cascade = "/nonexistent/cascade.xml"}), Error);
    EXPECT_THROW(CascadeDetector({.cascade = frontal_face, .scale_factor = 1.0}), Error) << "its scales would never end";
    const auto bogus = std::filesystem::temp_directory_path() / "saccade_not_a_cascade.xml";
    std::ofstream(bogus) << "<opencv_storage><nothing/></opencv_storage>\n";
    try {
        CascadeDetector detector({.cascade = bogus});
        ADD_FAILURE() << "accepted a file without a cascade";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not an OpenCV"), std::string::npos) << e.what();
    }
}

// A marker of side L on a plane with a known pose, rendered through the pinhole camera.
struct RenderedMarker {
    cv::Mat image;
    cv::Vec3d centre;  // camera coordinates, metres
};

RenderedMarker render_marker(int id, double length, cv::Vec3d centre, double yaw_degrees, const PinholeCamera& camera) {
    const int side = 240, quiet = 40;  // marker pixels and a white quiet zone around them
    cv::Mat marker;
    cv::aruco::drawMarker(aruco_dictionary("DICT_4X4_50"), id, side, marker);
    cv::copyMakeBorder(marker, marker, quiet, quiet, quiet, quiet, cv::BORDER_CONSTANT, cv::Scalar(255));
    const double half = length / 2 * (side + 2.0 * quiet) / side;  // the quiet zone lies on the plane too
    const std::vector<cv::Point3d> plane{{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
    const cv::Vec3d rotation(0, yaw_degrees * CV_PI / 180, 0);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(plane, rotation, centre, camera.matrix(), cv::noArray(), projected);
    // The outer edges of the marker image: pixel centres are at integers, so its corners at −½.
    const float w = static_cast<float>(marker.cols) - 0.5f, h = static_cast<float>(marker.rows) - 0.5f;
    const std::vector<cv::Point2f> from{{-0.5f, -0.5f}, {w, -0.5f}, {w, h}, {-0.5f, h}};
    const std::vector<cv::Point2f> to(projected.begin(), projected.end());
    RenderedMarker rendered{cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)), centre};
    cv::warpPerspective(marker, rendered.image, cv::getPerspectiveTransform(from, to), rendered.image.size(),
                        cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
    return rendered;
}

TEST(ArucoDetector, GivesTheIdentityAndThePoseOfARenderedMarker) {
    const ArucoDetectorConfig config{.camera = PinholeCamera{}};
    ArucoDetector detector(config);
    for (const auto& [centre, yaw] : {std::pair{cv::Vec3d(0.10, -0.05, 1.5), 20.0}, std::pair{cv::Vec3d(-0.3, 0.1, 2.5), -35.0},
                                      std::pair{cv::Vec3d(0.0, 0.0, 1.0), 0.0}}) {
        const RenderedMarker rendered = render_marker(7, config.marker_length, centre, yaw, *config.camera);
        const auto found = detector.detect(rendered.image);
        ASSERT_EQ(found.size(), 1u) << "marker at " << centre;
        EXPECT_EQ(found[0].identity, 7);
        ASSERT_TRUE(found[0].position.has_value());
        // Within 2 % of the distance: corner localisation to a fraction of a pixel.
        EXPECT_LT(cv::norm(*found[0].position - centre), 0.02 * cv::norm(centre)) << *found[0].position << " vs " << centre;
    }
}

// The position's covariance: σ·z/f across the line of sight, σ·z²/(f·side) along it, so a marker
// twice as far is known twice as badly across and four times as badly in depth.
TEST(ArucoDetector, ThePositionsCovarianceGrowsWithTheDistance) {
    const PinholeCamera camera{.fx = 500, .fy = 500, .cx = 320, .cy = 240};
    const cv::Matx33d near = marker_position_covariance({0, 0, 1}, 0.5, camera, 0.2);
    EXPECT_NEAR(std::sqrt(near(0, 0)), 0.5 / 500, 1e-12);
    EXPECT_NEAR(std::sqrt(near(2, 2)), 0.5 / (500 * 0.2), 1e-12);
    EXPECT_NEAR(near(0, 2), 0, 1e-15);
    const cv::Matx33d far = marker_position_covariance({0, 0, 2}, 0.5, camera, 0.2);
    EXPECT_NEAR(far(0, 0), 4 * near(0, 0), 1e-12);
    EXPECT_NEAR(far(2, 2), 16 * near(2, 2), 1e-12);
    // Off the axis the depth error lies along the line of sight.
    const cv::Vec3d p(1, 0, 1);
    const cv::Matx33d oblique = marker_position_covariance(p, 0.5, camera, 0.2);
    const cv::Vec3d u = cv::normalize(p);
    const cv::Vec3d across(u[2], 0, -u[0]);
    EXPECT_NEAR((u.t() * oblique * u)(0), std::pow(0.5 / (500 * 0.2), 2), 1e-12);
    EXPECT_NEAR((across.t() * oblique * across)(0), std::pow(0.5 / 500, 2), 1e-12);

    const ArucoDetectorConfig config{.camera = camera};
    ArucoDetector detector(config);
    const auto found = detector.detect(render_marker(7, config.marker_length, {0, 0, 1.5}, 0, camera).image);
    ASSERT_EQ(found.size(), 1u);
    ASSERT_TRUE(found[0].position_covariance.has_value());
    EXPECT_GT((*found[0].position_covariance)(2, 2), (*found[0].position_covariance)(0, 0));
    EXPECT_THROW(ArucoDetector({.corner_sigma = 0}), Error);
}

TEST(ArucoDetector, SearchesOnlyTheRegionAndReportsImageCoordinates) {
    const ArucoDetectorConfig config;
    ArucoDetector detector(config);
    const RenderedMarker rendered = render_marker(11, config.marker_length, {0.25, 0.0, 1.5}, 10, PinholeCamera{});
    const auto whole = detector.detect(rendered.image);
    ASSERT_EQ(whole.size(), 1u);
    const cv::Rect box = whole[0].box;
    const cv::Rect around(box.x - 20, box.y - 20, box.width + 40, box.height + 40);
    const auto inside = detector.detect(rendered.image, around);
    ASSERT_EQ(inside.size(), 1u);
    EXPECT_LE(cv::norm(inside[0].box.tl() - box.tl()), 1.0);
    EXPECT_TRUE(detector.detect(rendered.image, {0, 0, box.x - 10, 480}).empty());
    EXPECT_FALSE(inside[0].position.has_value()) << "no camera, no pose";
    EXPECT_THROW(ArucoDetector({.dictionary = "DICT_9X9_1"}), Error);
}

}  // namespace
}  // namespace saccade
