// Pop-out with the stimuli of the literature (Treisman's search arrays, as Itti & Koch 2000 use
// them): a red bar among green ones, a green bar among red ones, an odd orientation and an odd
// intensity, on black and on grey, the singleton at a random place of the array. The first
// attended location falls on the singleton, on both backends.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "saccade/saccade.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

struct Bar {
    cv::Scalar colour;  // BGR
    double angle;       // degrees
};

struct Stimulus {
    std::string name;
    Bar distractor, singleton;
    cv::Scalar background;
};

const cv::Scalar black(0, 0, 0), grey(128, 128, 128);
const cv::Scalar red(0, 0, 255), green(0, 255, 0), white(255, 255, 255);

// Pure red and pure green are equally bright by I = (r + g + b)/3, and each differs from black
// (and from grey) alike: only the colour contrast with its neighbours tells the singleton apart.
const std::vector<Stimulus> stimuli{
    {"red among green on black", {green, 0}, {red, 0}, black},
    {"green among red on black", {red, 0}, {green, 0}, black},
    {"red among green on grey", {green, 0}, {red, 0}, grey},
    {"green among red on grey", {red, 0}, {green, 0}, grey},
    {"vertical among horizontal on black", {white, 0}, {white, 90}, black},
    {"vertical among horizontal on grey", {white, 0}, {white, 90}, grey},
    {"bright among dim on black", {{128, 128, 128}, 45}, {white, 45}, black},
    {"bright among dim on grey", {{180, 180, 180}, 45}, {white, 45}, grey},
};

constexpr unsigned arrays_per_stimulus = 10;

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

// A 7 × 5 grid of jittered bars in the middle of a 640×480 frame, one cell, chosen by the seed,
// holding the singleton.
SearchArray make_array(const Stimulus& stimulus, unsigned seed) {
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
            if (is_target) array.singleton = centre;
        }
    return array;
}

// Every stimulus's arrays: the first fixation within 40 pixels (half the grid's spacing) of the
// singleton in at least 95 % of them in all, and in most of each stimulus's.
void expect_pop_out(Backend backend) {
    Pipeline pipeline(Config{}, backend);
    unsigned hits = 0, arrays = 0;
    std::string misses;
    for (const Stimulus& stimulus : stimuli) {
        unsigned stimulus_hits = 0;
        for (unsigned seed = 1; seed <= arrays_per_stimulus; ++seed) {
            const SearchArray array = make_array(stimulus, seed);
            pipeline.reset();
            const Maps& maps = pipeline.process(array.image);
            const auto fixations = attend(maps, maps.saliency, 1);
            ASSERT_EQ(fixations.size(), 1u);
            const bool hit = cv::norm(fixations[0].position - array.singleton) < 40.0;
            stimulus_hits += hit;
            if (!hit)
                misses += "\n" + stimulus.name + ", seed " + std::to_string(seed) + ": attended (" +
                          std::to_string(fixations[0].position.x) + ", " + std::to_string(fixations[0].position.y) +
                          "), singleton at (" + std::to_string(array.singleton.x) + ", " + std::to_string(array.singleton.y) + ")";
        }
        EXPECT_GE(stimulus_hits, arrays_per_stimulus * 8 / 10) << stimulus.name << misses;
        hits += stimulus_hits;
        arrays += arrays_per_stimulus;
    }
    EXPECT_GE(hits, arrays * 95 / 100) << hits << " of " << arrays << " arrays" << misses;
}

TEST(PopOut, CanonicalSingletonsOnTheCpu) { expect_pop_out(Backend::cpu); }

class VulkanPopOut : public test::VulkanTest {};

TEST_F(VulkanPopOut, CanonicalSingletonsOnVulkan) { expect_pop_out(Backend::vulkan); }

}  // namespace
}  // namespace saccade
