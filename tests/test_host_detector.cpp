// Detection in a region: a Haar cascade on a sample video frame, ArUco markers with their 3-D
// position on a synthetic image.
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "aruco_detector.hpp"
#include "cascade_detector.hpp"
#include "saccade/error.hpp"
#include "test_data.hpp"

namespace saccade {
namespace {

const std::filesystem::path face_cascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

double iou(const cv::Rect& a, const cv::Rect& b) { return double((a & b).area()) / double((a | b).area()); }

cv::Rect grown(const cv::Rect& box, double fraction) {
    const int dx = int(box.width * fraction), dy = int(box.height * fraction);
    return {box.x - dx, box.y - dy, box.width + 2 * dx, box.height + 2 * dy};
}

// Frame 4 of Megamind.avi (720×528) shows the face large and frontal.
cv::Mat megamind_face_frame() {
    cv::VideoCapture video(test::data_file("Megamind.avi").string());
    cv::Mat frame;
    for (int i = 0; i <= 4; ++i) video.read(frame);
    return frame;
}

TEST(HostCascadeDetector, FindsTheFaceInItsFoaAsInTheWholeImage) {
    const cv::Mat frame = megamind_face_frame();
    ASSERT_FALSE(frame.empty());
    const cv::Rect whole(0, 0, frame.cols, frame.rows);
    CascadeDetector detector(face_cascade);
    const auto everywhere = detector.detect(frame, whole);
    ASSERT_TRUE(everywhere);
    EXPECT_GE(everywhere->box.width, 100);  // the largest hit: the face, not a small false alarm
    EXPECT_FALSE(everywhere->position);

    const auto in_foa = detector.detect(frame, grown(everywhere->box, 0.5));
    ASSERT_TRUE(in_foa);
    EXPECT_GT(iou(in_foa->box, everywhere->box), 0.7);  // in image pixels, not the region's
}

TEST(HostCascadeDetector, RegionsTooSmallOrOutsideFindNothing) {
    const cv::Mat frame = megamind_face_frame();
    CascadeDetector detector(face_cascade);
    EXPECT_FALSE(detector.detect(frame, {300, 200, 20, 20}));    // below the 24-pixel window
    EXPECT_FALSE(detector.detect(frame, {frame.cols, 0, 100, 100}));
    EXPECT_THROW(detector.detect(cv::Mat(), {0, 0, 10, 10}), Error);
}

TEST(HostCascadeDetector, NoCascadeFileIsAnErrorNamingIt) {
    try {
        CascadeDetector("/nonexistent/face.xml");
        ADD_FAILURE() << "no saccade::Error was thrown";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/face.xml: not an OpenCV cascade file");
    }
}

// A white 640×480 image with marker 7 (black square of 100 px at x, y ∈ [400, 500) × [150, 250))
// and marker 3 (at [100, 200) × [300, 400)) of DICT_4X4_50.
cv::Mat two_markers() {
    cv::Mat image(480, 640, CV_8UC3, cv::Scalar::all(255));
    const auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    cv::Mat marker;
    cv::aruco::drawMarker(dictionary, 7, 100, marker);
    cv::cvtColor(marker, image(cv::Rect(400, 150, 100, 100)), cv::COLOR_GRAY2BGR);
    cv::aruco::drawMarker(dictionary, 3, 100, marker);
    cv::cvtColor(marker, image(cv::Rect(100, 300, 100, 100)), cv::COLOR_GRAY2BGR);
    return image;
}

const cv::Rect around_7(370, 120, 160, 160), around_3(70, 270, 160, 160);

TEST(HostArucoDetector, FindsItsMarkerInTheRegionAndNotAnother) {
    const cv::Mat image = two_markers();
    ArucoDetector seven(7);
    const auto found = seven.detect(image, around_7);
    ASSERT_TRUE(found);
    EXPECT_GT(iou(found->box, {400, 150, 100, 100}), 0.95);
    EXPECT_FALSE(found->position);  // no camera given
    EXPECT_FALSE(seven.detect(image, around_3));  // marker 3 is another target
    EXPECT_TRUE(ArucoDetector(3).detect(image, around_3));
    EXPECT_TRUE(seven.detect(image, {0, 0, 640, 480}));
}

TEST(HostArucoDetector, GivesTheMarkersPositionWithCameraIntrinsics) {
    // f = 500 px: a marker of 0.1 m seen 100 px wide is 0.5 m away; its centre (450, 200) lies
    // (130, −40) px off the principal point, (0.13, −0.04) m at that depth.
    const CameraIntrinsics camera{500, 500, 320, 240};
    ArucoDetector seven(7, {.marker_length = 0.1}, camera);
    const auto found = seven.detect(two_markers(), around_7);
    ASSERT_TRUE(found && found->position);
    const cv::Vec3d p = *found->position;
    EXPECT_NEAR(p[0], 0.13, 0.005);
    EXPECT_NEAR(p[1], -0.04, 0.005);
    EXPECT_NEAR(p[2], 0.5, 0.01);
}

TEST(HostArucoDetector, RejectsIdsOutsideTheDictionaryAndBadLengths) {
    EXPECT_THROW(ArucoDetector(50), Error);  // DICT_4X4_50 has ids 0 … 49
    EXPECT_THROW(ArucoDetector(-1), Error);
    EXPECT_THROW(ArucoDetector(7, {.marker_length = 0}), Error);
    EXPECT_THROW(ArucoDetector(7, {.dictionary = 99}), Error);
}

}  // namespace
}  // namespace saccade
