// Pop-out: in search arrays made here, the first attended location falls on the singleton.
#include <random>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "saccade/saccade.hpp"

namespace saccade {
namespace {

struct Bar {
    cv::Scalar colour;
    double angle;  // degrees
};

struct SearchArray {
    cv::Mat image;
    cv::Point2f singleton;
};

void draw_bar(cv::Mat& image, cv::Point2f centre, const Bar& bar) {
    cv::Point2f corners[4];
    cv::RotatedRect(centre, cv::Size2f(36, 10), static_cast<float>(bar.angle)).points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(image, polygon, bar.colour, cv::LINE_AA);
}

// A 7 × 5 grid of jittered bars on black, in the middle of a 640×480 frame, one cell holding
// the singleton.
SearchArray make_array(const Bar& distractor, const Bar& singleton, unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_int_distribution<int> cell_x(0, 6), cell_y(0, 4);
    std::uniform_real_distribution<float> jitter(-8, 8);
    const cv::Point target(cell_x(random), cell_y(random));
    SearchArray array{cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)), {}};
    for (int gy = 0; gy < 5; ++gy)
        for (int gx = 0; gx < 7; ++gx) {
            const cv::Point2f centre(80 + 80 * gx + jitter(random), 80 + 80 * gy + jitter(random));
            const bool is_target = cv::Point(gx, gy) == target;
            draw_bar(array.image, centre, is_target ? singleton : distractor);
            if (is_target) array.singleton = centre;
        }
    return array;
}

void expect_first_fixation_on_singleton(const Bar& distractor, const Bar& singleton) {
    Pipeline pipeline(Config{});
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const SearchArray array = make_array(distractor, singleton, seed);
        pipeline.reset();
        const Maps& maps = pipeline.process(array.image);
        const auto fixations = attend(maps.saliency, maps.input_size, 1);
        ASSERT_EQ(fixations.size(), 1u);
        EXPECT_LT(cv::norm(fixations[0].position - array.singleton), 40.0)
            << "seed " << seed << ": attended " << fixations[0].position << ", singleton at " << array.singleton;
    }
}

// |RG(c) − RG(s)| sees pure red (RG = +3) and pure green (RG = −3) on black alike, so the green
// bars are less saturated (RG = −0.7); the red bar is the dimmer one, so that intensity is not
// what makes it pop out.
TEST(PopOut, ColourSingletonRedAmongGreen) {
    expect_first_fixation_on_singleton({{90, 170, 90}, 0}, {{0, 0, 220}, 0});
}

TEST(PopOut, OrientationSingletonVerticalAmongHorizontal) {
    expect_first_fixation_on_singleton({{200, 200, 200}, 0}, {{200, 200, 200}, 90});
}

TEST(PopOut, IntensitySingletonBrightAmongDim) {
    expect_first_fixation_on_singleton({{90, 90, 90}, 45}, {{255, 255, 255}, 45});
}

}  // namespace
}  // namespace saccade
