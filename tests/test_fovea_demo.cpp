// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The second paper's control loop in the simulated world (sim/fovea_demo.hpp): the visit memory in
// world directions, the head that brings each region to the fovea centre, the difference fovea
// only while the head is still, the stereo pair, and `saccade demo --model goncalves`.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "program_fixture.hpp"
#include "run_output_checks.hpp"
#include "vulkan_test_support.hpp"
#include "saccade/error.hpp"
#include "sim/fovea_demo.hpp"
#include "sim/learning/weight_policy.hpp"
#include "sim/scene.hpp"

namespace saccade {
namespace {

const PinholeCamera camera;  // 640 × 480: regions of 40 × 30 pixels with size 16

glm::dvec3 direction_at(const RobotState& robot, cv::Point2d pixel) { return direction_through(robot.camera(), camera, pixel); }

TEST(VisitedDirections, AVisitTurnsOffTheRegionsNearItWhereverTheHeadLooks) {
    VisitedDirections visits(16, 256);
    RobotState robot;
    visits.visit(direction_at(robot, {100, 100}));  // in region (2, 3)
    auto [T, E] = visits.maps(robot.camera(), camera);
    EXPECT_EQ(T.at<float>(3, 2), 0.0f);
    EXPECT_EQ(E.at<float>(3, 2), 0.0f) << "visited just now";
    // Half a region's diagonal is 25 pixels: the visit at (100, 100) lies 20 px from the regions
    // beside (2, 3) on the left and right, 10 px from the one above, 20 px from the one below,
    // 22.4 px from the two above those beside, 28.3 px from the two below them.
    for (const cv::Point region : {cv::Point(1, 3), cv::Point(3, 3), cv::Point(2, 2), cv::Point(2, 4), cv::Point(1, 2), cv::Point(3, 2)})
        EXPECT_EQ(T.at<float>(region), 0.0f) << region;
    EXPECT_EQ(T.at<float>(cv::Point(1, 4)), 1.0f);
    EXPECT_EQ(cv::countNonZero(T == 0), 7);

    // The head turns left: the same direction lies further right in the image, and so does the
    // visited region.
    robot.pan = 0.2;
    cv::Point2d moved;
    ASSERT_TRUE(project(robot.camera(), camera, robot.camera().centre + direction_at(RobotState{}, {100, 100}), moved));
    std::tie(T, E) = visits.maps(robot.camera(), camera);
    ASSERT_GT(moved.x, 200.0);
    EXPECT_EQ(T.at<float>(static_cast<int>(moved.y / 30), static_cast<int>(moved.x / 40)), 0.0f);
    EXPECT_EQ(T.at<float>(3, 2), 1.0f) << "the region the visit left";

    // E grows back linearly over the memory, and a visit older than the memory is forgotten.
    for (int k = 0; k < 128; ++k) visits.visit(direction_at(RobotState{}, {600, 450}));
    std::tie(T, E) = visits.maps(RobotState{}.camera(), camera);
    EXPECT_FLOAT_EQ(E.at<float>(3, 2), 128.0f / 256.0f);
    for (int k = 0; k < 128; ++k) visits.visit(direction_at(RobotState{}, {600, 450}));
    std::tie(T, E) = visits.maps(RobotState{}.camera(), camera);
    EXPECT_EQ(T.at<float>(3, 2), 1.0f);
    EXPECT_EQ(E.at<float>(3, 2), 1.0f);
    EXPECT_EQ(T.at<float>(15, 15), 0.0f);

    robot = RobotState{};
    robot.pan = std::numbers::pi;  // the visits are behind the camera now
    std::tie(T, E) = visits.maps(robot.camera(), camera);
    EXPECT_EQ(cv::countNonZero(T == 0), 0);

    EXPECT_THROW(VisitedDirections(16, 0), Error);
    EXPECT_THROW(VisitedDirections(0, 10), Error);
}

// Level-0 maps of a view whose feature salience is `features` everywhere, with T = E = P = H = 0
// so that S is the features alone.
FoveaMaps view_of(float features) {
    FoveaMaps maps;
    maps.size = 16;
    maps.windows = {cv::Rect(0, 0, camera.size.width, camera.size.height)};
    maps.S = cv::Mat(16, 16, CV_32F, cv::Scalar(features));
    for (cv::Mat* m : {&maps.E, &maps.T, &maps.P, &maps.H}) *m = cv::Mat::zeros(16, 16, CV_32F);
    return maps;
}

RobotState looking(double pan, double tilt) {
    RobotState robot;
    robot.pan = pan, robot.tilt = tilt;
    return robot;
}

TEST(EnvironmentMap, AnUnseenDirectionFirstThenARememberedRegionThatBeatsTheView) {
    const TaskWeights monitor = Profiles{}.monitor;  // w_E = 3, w_T = 1
    EnvironmentMap environment(camera, 16, 1.6, 0.5);
    VisitedDirections visits(16, 256);
    ASSERT_EQ(environment.cells(), 42 * 18) << "3.2 by 1 rad in cells of 40/525 by 30/525 rad";
    FoveaMaps view = view_of(1.0f);
    view.S.at<float>(8, 8) = 2.0f;  // one region stands out, at the image centre
    environment.observe(view, monitor, looking(0, 0));
    EXPECT_GT(environment.seen(), 100);
    EXPECT_LT(environment.seen(), environment.cells() / 2);
    // Unseen counts as the most salient seen, 2, with E = T = 1: 2 + 3 + 1 beats 2 in view; of the
    // unseen cells the nearest: just beside the view, half the field of view (0.55 rad) away.
    std::optional<EnvironmentLook> look = environment.better_out_of_view(view, monitor, looking(0, 0), visits);
    ASSERT_TRUE(look);
    EXPECT_TRUE(look->unseen);
    EXPECT_FLOAT_EQ(look->saliency, 6.0f);
    EXPECT_NEAR(std::max(std::abs(look->pan), std::abs(look->tilt) * 0.55 / 0.42), 0.55, 0.1);

    // Every direction seen, the region that stood out is remembered once out of view: it beats a
    // view of 1s (2 + 3 + 1 against 1), and the head is sent to centre it.
    for (double pan = -1.6; pan <= 1.6; pan += 0.2)
        for (double tilt = -0.5; tilt <= 0.5; tilt += 0.2) environment.observe(view_of(1.0f), monitor, looking(pan, tilt));
    const glm::dvec3 standing_out = direction_through(looking(-1, 0).camera(), camera, {8.5 * 40, 8.5 * 30});
    environment.observe(view, monitor, looking(-1, 0));
    ASSERT_EQ(environment.seen(), environment.cells());
    look = environment.better_out_of_view(view_of(1.0f), monitor, looking(1, 0), visits);
    ASSERT_TRUE(look);
    EXPECT_FALSE(look->unseen);
    EXPECT_FLOAT_EQ(look->saliency, 6.0f);
    EXPECT_LT(std::acos(glm::dot(looking(look->pan, look->tilt).camera().forward, glm::normalize(standing_out))), 0.05);
    // Visited, it loses T and E: 2 + 0 + 0 loses to the 1s out of view that were never visited.
    visits.visit(standing_out);
    look = environment.better_out_of_view(view_of(1.0f), monitor, looking(1, 0), visits);
    ASSERT_TRUE(look);
    EXPECT_FLOAT_EQ(look->saliency, 5.0f);
    // And nothing out of view beats a view whose best region is as good.
    EXPECT_FALSE(environment.better_out_of_view(view_of(5.0f), monitor, looking(1, 0), visits));
    // A behaviour whose visits reset neither map weighs the cell with T = E = 1, visited or not.
    VisitedDirections kept(16, 256, {.T = false, .E = false});
    kept.visit(standing_out);
    look = environment.better_out_of_view(view_of(1.0f), monitor, looking(1, 0), kept);
    ASSERT_TRUE(look);
    EXPECT_FLOAT_EQ(look->saliency, 6.0f);
    EXPECT_THROW(environment.observe(FoveaMaps{}, monitor, looking(0, 0)), Error);
    EXPECT_THROW(EnvironmentMap(camera, 0, 1.6, 0.5), Error);
    EXPECT_THROW(EnvironmentMap(camera, 16, 0, 0.5), Error);
    EXPECT_THROW(EnvironmentMap(camera, 16, 1.6, 1.6), Error);
}

struct Fixated {
    long frame;
    glm::dvec3 direction;
    std::string what;
};

// The fixations of a run, and checks on every frame of it.
std::vector<Fixated> run_demo(const FoveaDemoConfig& config, const std::function<void(const FoveaDemo&)>& check = {}) {
    FoveaDemo demo(config);
    std::vector<Fixated> fixations;
    while (demo.step()) {
        if (check) check(demo);
        if (demo.record().attended()) fixations.push_back({demo.record().frame, demo.record().fixated_direction, demo.record().fixated});
    }
    return fixations;
}

// Where the head was sent in a frame: the attended region's direction, or the unseen one looked at.
std::optional<glm::dvec3> target_of(const FoveaDemoRecord& r) {
    if (r.attended()) return r.fixated_direction;
    if (!r.look) return std::nullopt;
    RobotState looking;
    looking.pan = r.look->pan, looking.tilt = r.look->tilt;
    return looking.camera().forward;
}

TEST(FoveaDemo, TheHeadBringsEachRegionToTheFoveaCentreAndStaysStillThereTwoFrames) {
    std::optional<glm::dvec3> last;
    long still_since = 0;
    int centred = 0, in_view = 0;
    const std::vector<Fixated> fixations = run_demo({.max_frames = 240}, [&](const FoveaDemo& demo) {
        const FoveaDemoRecord& r = demo.record();
        still_since = r.head_still ? still_since : r.frame;
        EXPECT_EQ(r.fovea_centre, cv::Point2f(319.5f, 239.5f)) << "frame " << r.frame;
        const std::optional<glm::dvec3> target = target_of(r);
        if (!target) return;
        EXPECT_GE(r.frame - still_since, 1) << "a region is chosen on the second frame with the head still";
        // Where the last target lies now that the head has turned to it, unless a limit stopped it.
        if (last && std::abs(r.tilt) < 0.49 && std::abs(r.pan) < 1.59) {
            RobotState at_frame = demo.robot();  // which has begun the next turn since
            at_frame.pan = r.pan, at_frame.tilt = r.tilt;
            cv::Point2d pixel;
            ASSERT_TRUE(project(at_frame.camera(), camera, at_frame.camera().centre + *last, pixel));
            EXPECT_LT(cv::norm(pixel - cv::Point2d(camera.cx, camera.cy)), 1.0) << "frame " << r.frame;
            ++centred;
        }
        last = target;
        in_view += r.fixation.has_value();
    });
    EXPECT_GE(fixations.size(), 20u);
    EXPECT_GE(in_view, 5);
    EXPECT_GE(centred, 20);
}

TEST(FoveaDemo, MotionComesOnlyFromFramesOfOneViewAndDisparityFromTheSecondCamera) {
    int moving = 0, with_motion = 0, with_disparity = 0;
    run_demo({.max_frames = 80}, [&](const FoveaDemo& demo) {
        double motion = 0, disparity = 0;
        cv::minMaxLoc(demo.maps().M, nullptr, &motion);
        cv::minMaxLoc(demo.maps().D, nullptr, &disparity);
        if (!demo.record().head_still) {
            ++moving;
            EXPECT_EQ(motion, 0.0) << "frame " << demo.record().frame << ": the head turned since the frame before";
        }
        with_motion += motion > 0;
        with_disparity += disparity > 0;
    });
    EXPECT_GE(moving, 10);
    EXPECT_GE(with_motion, 5) << "the walking person, seen from a still head";
    EXPECT_EQ(with_disparity, 80) << "the right camera sees the room 0.12 m to the right";
}

// Monitor (the paper's Sec. 6: the system "keeps visiting all regions of the environment" and
// "a region is never visited twice in a row"; with T and E in world directions, not within the
// memory at all). Whole scene: each quarter of the head's pan range and each half of its tilt
// range (the directions the head can centre, from the base) holds a region it attended. Without
// repeating itself: every region attended lies at least half a region's diagonal (25 pixels at
// the image centre, 2.7 degrees) from every earlier one.
TEST(FoveaDemo, MonitorVisitsTheWholeSceneWithoutRepeatingItself) {
    const FoveaDemoConfig monitor{.behaviour = Profile::monitor, .max_frames = 300};
    const double apart = std::atan(25.0 / camera.fx);
    for (unsigned seed : {1u, 2u, 3u}) {
        FoveaDemoConfig config = monitor;
        config.seed = seed;
        const std::vector<Fixated> fixations = run_demo(config);
        ASSERT_GE(fixations.size(), 30u) << "seed " << seed;
        std::map<std::pair<int, int>, int> sectors;  // (pan quarter, tilt half)
        for (const Fixated& f : fixations) {
            const auto [pan, tilt] = head_angles_along(RobotState{}, f.direction);
            const int quarter = std::clamp(static_cast<int>(std::floor((pan + monitor.pan_limit) / (monitor.pan_limit / 2))), 0, 3);
            ++sectors[{quarter, tilt < 0 ? 0 : 1}];
        }
        for (int quarter = 0; quarter < 4; ++quarter)
            for (int half = 0; half < 2; ++half)
                EXPECT_GE((sectors[{quarter, half}]), 1) << "seed " << seed << ": pan quarter " << quarter << ", tilt half " << half;
        for (std::size_t i = 1; i < fixations.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                EXPECT_GT(std::acos(std::min(1.0, glm::dot(fixations[i].direction, fixations[j].direction))), 0.99 * apart)
                    << "seed " << seed << ": frame " << fixations[i].frame << " fixates where frame " << fixations[j].frame << " did";
    }
}

// What the first `count` regions a run attends lie on ("sign N", "spot", "person" or "room"),
// fewer if a search ends or `max_frames` runs out first.
std::vector<std::string> first_attended(const FoveaDemoConfig& config, std::size_t count) {
    FoveaDemo demo(config);
    std::vector<std::string> attended;
    while (attended.size() < count && !demo.found() && demo.step())
        if (demo.record().attended()) attended.push_back(demo.record().fixated);
    return attended;
}

bool is_sign(const std::string& name) { return name.rfind("sign ", 0) == 0; }

// Search (Sec. 6: "given a model, the system has to find a similar occurrence"): with the model of
// sign 1, 2 or 3, every region the search attends until it confirms the sign is a sign, the named
// sign's kind (the signs differ only in their markers, which level 0 does not resolve). Without
// the model (W = 1, the search profile alone), and with monitor's profile, the first region
// attended is no sign, and fewer than 3 of the first five are (of fewer, where the search ends first).
TEST(FoveaDemo, SearchAttendsToASignFirst) {
    for (unsigned seed : {1u, 2u}) {
        for (int sign : {1, 2, 3}) {
            const std::vector<std::string> attended =
                first_attended({.behaviour = Profile::search, .seed = seed, .max_frames = 300, .target_sign = sign}, 300);
            ASSERT_FALSE(attended.empty()) << "seed " << seed << ", sign " << sign;
            for (const std::string& a : attended) EXPECT_TRUE(is_sign(a)) << "seed " << seed << ", sign " << sign << ": " << a;
        }
        for (const FoveaDemoConfig& without : {FoveaDemoConfig{.behaviour = Profile::search, .seed = seed, .search_by_model = false},
                                               FoveaDemoConfig{.behaviour = Profile::monitor, .seed = seed}}) {
            const std::vector<std::string> attended = first_attended(without, 5);
            const std::string what = std::string(without.search_by_model ? "monitor" : "search without the model") + ", seed " +
                                     std::to_string(seed);
            if (without.behaviour == Profile::monitor) ASSERT_EQ(attended.size(), 5u) << what;  // it never ends
            ASSERT_FALSE(attended.empty()) << what;
            EXPECT_FALSE(is_sign(attended.front())) << what << ": " << attended.front();
            EXPECT_LT(std::ranges::count_if(attended, is_sign), 3) << what;
        }
    }
}

// Sec. 6's "confirm or else discard": each region the search visits is confirmed where the fovea
// shows the named sign's marker, and the search ends there; another sign visited on the way is
// discarded.
TEST(FoveaDemo, SearchConfirmsTheNamedSignAndEndsThere) {
    for (unsigned seed : {1u, 2u}) {
        for (int sign : {1, 2, 3}) {
            const std::string what = "seed " + std::to_string(seed) + ", sign " + std::to_string(sign);
            FoveaDemo demo({.behaviour = Profile::search, .seed = seed, .max_frames = 300, .target_sign = sign});
            std::vector<std::string> attended;
            std::optional<long> found_at;
            while (demo.step() && (!found_at || demo.record().frame < *found_at + 30)) {  // 30 frames more: still ended
                const FoveaDemoRecord& r = demo.record();
                if (r.found) found_at = r.frame;
                if (r.attended()) {
                    EXPECT_FALSE(found_at) << what << ": frame " << r.frame << " attends where or after the search ended";
                    attended.push_back(r.fixated);
                }
            }
            ASSERT_TRUE(found_at) << what;
            ASSERT_FALSE(attended.empty()) << what;
            ASSERT_TRUE(demo.found()) << what;
            EXPECT_EQ(demo.found()->frame, *found_at) << what;
            EXPECT_EQ(demo.found()->regions_attended, static_cast<int>(attended.size())) << what;
            EXPECT_EQ(attended.back(), "sign " + std::to_string(sign)) << what;
            if (sign != 1)
                EXPECT_TRUE(std::ranges::any_of(attended, [&](const std::string& a) { return is_sign(a) && a != attended.back(); }))
                    << what << ": another sign, discarded on the way";
        }
    }
}

// Reach (Sec. 6: attention kept on the object "while moving an arm to reach and grasp" it): the
// head starts on sign 1, which the hand touches (H = 1 on the regions its panel covers). At least
// 90 % of the fixations land on the sign, and 90 % lie within 60 pixels of the fovea centre (the
// sign's half diagonal in view is 67).
TEST(FoveaDemo, ReachKeepsAttentionNearTheFoveaOnTheReachedObject) {
    for (unsigned seed : {1u, 2u, 3u}) {
        int fixations = 0, on_sign = 0, near_centre = 0;
        run_demo({.behaviour = Profile::reach, .seed = seed, .max_frames = 150, .reached_sign = 1}, [&](const FoveaDemo& demo) {
            const FoveaDemoRecord& r = demo.record();
            EXPECT_FALSE(r.look) << "reach attends to the view";
            if (!r.fixation) return;
            ++fixations;
            on_sign += r.fixated == "sign 1";
            near_centre += cv::norm(r.fixation->position - r.fovea_centre) < 60;
        });
        ASSERT_GE(fixations, 40) << "seed " << seed;
        EXPECT_GE(on_sign, 0.9 * fixations) << "seed " << seed;
        EXPECT_GE(near_centre, 0.9 * fixations) << "seed " << seed;
    }
}

// Avoid (Sec. 6: the agent detects the obstacle that comes close, by disparity and motion): the
// person walks up to the robot and stops 1.5 m in front of it. Of the regions attended while it
// walks within 3 m of the camera, at least 90 % lie on it (the box of its panel, grown by 0.1 m),
// and more than monitor's under the same approach.
TEST(FoveaDemo, AvoidAttendsToWhatComesClose) {
    const auto share_on_person = [](Profile behaviour, unsigned seed) {
        int near = 0, on_person = 0;
        run_demo({.behaviour = behaviour, .seed = seed, .max_frames = 110, .person_stops_at = 1.5}, [&](const FoveaDemo& demo) {
            const FoveaDemoRecord& r = demo.record();
            const glm::dvec3 person = demo.world().person_position(r.time), camera_centre = demo.robot().camera().centre;
            const bool walking = glm::length(person - demo.world().person_position(r.time - 0.1)) > 0;
            if (!r.attended() || !walking || std::hypot(person.x - camera_centre.x, person.y - camera_centre.y) > 3.0) return;
            ++near;
            // Where the ray meets the plane of the person's panel, which faces −X.
            const glm::dvec3 d = r.fixated_direction, hit = camera_centre + (person.x - camera_centre.x) / d.x * d;
            on_person += d.x > 0 && std::abs(hit.y - person.y) < 0.3 + 0.1 && std::abs(hit.z - person.z) < 0.85 + 0.1;
        });
        EXPECT_GE(near, 4) << to_string(behaviour) << ", seed " << seed;
        return near > 0 ? static_cast<double>(on_person) / near : 0.0;
    };
    for (unsigned seed : {1u, 2u, 3u}) {
        const double avoid = share_on_person(Profile::avoid, seed), monitor = share_on_person(Profile::monitor, seed);
        EXPECT_GE(avoid, 0.9) << "seed " << seed;
        EXPECT_GT(avoid, monitor) << "seed " << seed;
    }
}

TEST(FoveaDemo, TheSameSeedGivesTheSameRunAndABadConfigurationIsRefused) {
    const auto a = run_demo({.seed = 4, .max_frames = 40}), b = run_demo({.seed = 4, .max_frames = 40});
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].direction, b[i].direction) << i;
    EXPECT_THROW(FoveaDemo({.max_frames = 0}), Error);
    EXPECT_THROW(FoveaDemo({.baseline = 0}), Error);
    EXPECT_THROW(FoveaDemo({.still_frames = 0}), Error);
    EXPECT_THROW(FoveaDemo({.behaviour = Profile::search, .target_sign = 7}), Error);
    EXPECT_THROW(FoveaDemo({.behaviour = Profile::reach, .reached_sign = 0}), Error);
    EXPECT_THROW(FoveaDemo({.person_stops_at = -1}), Error);
    EXPECT_THROW(FoveaDemo({.pan_limit = 0}), Error);
    EXPECT_THROW(FoveaDemo({.behaviour = Profile::reach, .reached_sign = 2, .pan_limit = 0.2}), Error) << "sign 2 lies 1.2 rad to the left";
}

// The loop on the Vulkan backend makes the CPU's choices: its maps are conformant, and the
// regions' winners are not ties.
class VulkanFoveaDemo : public test::VulkanTest {};

TEST_F(VulkanFoveaDemo, FixatesWhereTheCpuRunFixates) {
    const auto targets = [](Backend backend) {  // every frame's: where the head was sent, if anywhere
        std::vector<std::pair<long, glm::dvec3>> sent;
        run_demo({.max_frames = 90, .backend = backend}, [&](const FoveaDemo& demo) {
            if (const auto target = target_of(demo.record())) sent.emplace_back(demo.record().frame, *target);
        });
        return sent;
    };
    const auto cpu = targets(Backend::cpu), gpu = targets(Backend::vulkan);
    ASSERT_GE(cpu.size(), 12u);
    ASSERT_EQ(gpu.size(), cpu.size());
    for (std::size_t i = 0; i < cpu.size(); ++i) {
        EXPECT_EQ(gpu[i].first, cpu[i].first) << i;
        EXPECT_LT(glm::length(gpu[i].second - cpu[i].second), 1e-9) << "target " << i;
    }
}

class FoveaDemoProgram : public test::ProgramFixture {};

// A search's summary says where it confirmed the sign, as its timeline does; null before that.
TEST_F(FoveaDemoProgram, SearchReportsWhereItConfirmedTheSign) {
    test::ProgramResult result = run("demo --model goncalves --behaviour search --sign 3 --frames 40 --quiet --out " + test::quoted(out()));
    ASSERT_EQ(result.status, 0) << result.err;
    const std::vector<test::json> lines = test::json_lines(test::read_text(out() / "timeline.jsonl"));
    int attended = 0;
    std::optional<long> found_at;
    for (const test::json& line : lines) {
        if (!found_at && (!line["fixation"].is_null() || (line.contains("look") && !line["look"]["unseen"].get<bool>()))) ++attended;
        if (line.contains("found")) {
            EXPECT_FALSE(found_at) << "found twice";
            found_at = line["frame"].get<long>();
        }
    }
    ASSERT_TRUE(found_at);
    const test::json summary = test::json::parse(test::read_text(out() / "summary.json"));
    EXPECT_EQ(summary["found"]["sign"], 3);
    EXPECT_EQ(summary["found"]["frame"], *found_at);
    EXPECT_EQ(summary["found"]["regions_attended"], attended);

    result = run("demo --model goncalves --behaviour search --sign 3 --frames 3 --quiet --out " + test::quoted(out()));
    ASSERT_EQ(result.status, 0) << result.err;
    const test::json not_yet = test::json::parse(test::read_text(out() / "summary.json"));
    ASSERT_TRUE(not_yet.contains("found"));
    EXPECT_TRUE(not_yet["found"].is_null()) << "not yet found";
}

TEST_F(FoveaDemoProgram, WritesTheTimelineTheVideoAndASummaryThatAgrees) {
    const test::ProgramResult result = run("demo --model goncalves --behaviour monitor --frames 100 --quiet --out " + test::quoted(out()));
    ASSERT_EQ(result.status, 0) << result.err;
    const std::vector<test::json> lines = test::json_lines(test::read_text(out() / "timeline.jsonl"));
    ASSERT_EQ(lines.size(), 100u);
    std::map<std::string, long> fixated;
    long fixations = 0, out_of_view = 0, unseen = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const test::json& line = lines[i];
        EXPECT_EQ(line["frame"], static_cast<long>(i));
        EXPECT_EQ(line["behaviour"], "monitor");
        EXPECT_EQ(line["weights"]["E"], 3.0) << "the monitor profile";
        if (line.contains("look")) {
            EXPECT_TRUE(line["fixation"].is_null()) << "frame " << i << ": a look out of view instead of a fixation";
            if (line["look"]["unseen"].get<bool>()) {
                ++unseen;
                EXPECT_FALSE(line["look"].contains("fixated"));
            } else {
                ++out_of_view;
                ++fixated[line["look"]["fixated"].get<std::string>()];
            }
            continue;
        }
        if (line["fixation"].is_null()) continue;
        ++fixations;
        ++fixated[line["fixation"]["fixated"].get<std::string>()];
        EXPECT_GE(line["fixation"]["level"].get<int>(), 0);
    }
    const test::json summary = test::json::parse(test::read_text(out() / "summary.json"));
    EXPECT_EQ(summary["model"], "goncalves");
    EXPECT_EQ(summary["frames"], 100);
    EXPECT_EQ(summary["fixations"], fixations);
    EXPECT_EQ(summary["visits_out_of_view"], out_of_view);
    EXPECT_GE(fixations, 2);
    EXPECT_GE(out_of_view, 2);
    EXPECT_GE(unseen, 5) << "the head looks over its reach first";
    for (const auto& [what, count] : fixated) EXPECT_EQ(summary["fixated"][what], count) << what;
    EXPECT_FALSE(cv::imread((out() / "contact_sheet.png").string()).empty());
    EXPECT_EQ(test::annotated_video_frames(out()), 100);

    const test::ProgramResult itti_option = run("demo --model goncalves --experiment 1 --out " + test::quoted(out()));
    EXPECT_EQ(itti_option.status, test::failure_status);
    EXPECT_NE(itti_option.err.find("--experiment"), std::string::npos) << itti_option.err;
    const test::ProgramResult fovea_option = run("demo --behaviour search --out " + test::quoted(out()));
    EXPECT_EQ(fovea_option.status, test::failure_status);
    EXPECT_NE(fovea_option.err.find("--model goncalves"), std::string::npos) << fovea_option.err;
}

// --learn trains the behaviour's policy in the world, saves it and runs with its weights, and the
// summary compares them with uniform weights on held-out worlds; --policy runs a saved one again.
TEST_F(FoveaDemoProgram, LearnsAPolicyRunsWithItAndComparesItWithUniformWeights) {
    const std::string learn = "demo --model goncalves --behaviour search --learn 40 --held-out 2 --frames 6 --quiet --out ";
    const test::ProgramResult learned = run(learn + test::quoted(out()));
    ASSERT_EQ(learned.status, 0) << learned.err;
    const WeightPolicy policy = WeightPolicy::load(out() / "policy.json");
    const TaskWeights& weights = policy.weights(Profile::search, State::BU_s);
    const test::json summary = test::json::parse(test::read_text(out() / "summary.json"));
    const test::json& learning = summary["learning"];
    EXPECT_EQ(learning["episodes"], 40);
    EXPECT_EQ(learning["action"], policy.actions()[policy.best(Profile::search, State::BU_s)].name);
    for (const char* which : {"learned", "uniform"}) {
        const test::json& stats = learning["fixations_to_find"][which];
        EXPECT_EQ(stats["seeds"], 2) << which;
        EXPECT_EQ(stats["views_per_seed"], 10) << which;
        EXPECT_GE(stats["mean"].get<double>(), 1.0) << which;
        EXPECT_LE(stats["mean"].get<double>(), 7.0) << which << ": a sign not found counts as max_fixations + 1";
        EXPECT_GE(stats["std"].get<double>(), 0.0) << which;
    }
    const auto expect_policy_weights = [&](const std::filesystem::path& out_folder) {
        for (const test::json& line : test::json_lines(test::read_text(out_folder / "timeline.jsonl")))
            for (const auto& [name, member] : task_weight_names) EXPECT_EQ(line["weights"][std::string(name)], weights.*member) << name;
    };
    expect_policy_weights(out());

    const std::filesystem::path again = out().parent_path() / "again";
    const test::ProgramResult loaded = run("demo --model goncalves --behaviour search --policy " + test::quoted(out() / "policy.json") +
                                           " --held-out 2 --frames 4 --quiet --out " + test::quoted(again));
    ASSERT_EQ(loaded.status, 0) << loaded.err;
    expect_policy_weights(again);
    const test::json again_summary = test::json::parse(test::read_text(again / "summary.json"));
    EXPECT_EQ(again_summary["learning"]["fixations_to_find"], learning["fixations_to_find"]) << "the same policy, the same held-out worlds";

    test::expect_failure(run("demo --learn 5 --out " + test::quoted(again)), "are for --model goncalves");
    test::expect_failure(run("demo --model goncalves --learn 5 --policy " + test::quoted(out() / "policy.json") + " --out " + test::quoted(again)),
                         "--learn excludes --policy");
    test::expect_failure(run("demo --model goncalves --policy " + test::quoted(again / "none.json") + " --out " + test::quoted(again)),
                         "no such weight policy file");
}

}  // namespace
}  // namespace saccade
