// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The main paper's experiments in the simulated world: experiment 2's transitions, every target
// reached in order, t1 only under the threshold, the loss in operation, the
// uncertainty's rise and fall, mostly top-down frames, and the same timeline for the same seed.
#include <algorithm>
#include <cmath>
#include <set>

#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "app/report/frame_json.hpp"
#include "program_fixture.hpp"
#include "run_output_checks.hpp"
#include "saccade/error.hpp"
#include "sim/experiment.hpp"

namespace saccade {
namespace {

struct ExperimentRun {
    std::vector<FrameRecord> records;
    std::vector<std::string> reached;
};

ExperimentRun run_experiment(int experiment, unsigned seed = 1) {
    Experiment e({.experiment = experiment, .seed = seed});
    ExperimentRun run;
    for (bool going = true; going;) {
        going = e.step();
        run.records.push_back(e.record());
    }
    run.reached = e.targets_reached();
    return run;
}

// The transitions that change the state, with their targets, in order.
std::vector<std::string> state_changes(const ExperimentRun& run) {
    std::vector<std::string> changes;
    for (const FrameRecord& r : run.records)
        for (const auto& t : r.transitions)
            if (t.name != "tt") changes.push_back(t.name + " " + t.target.value_or(""));
    return changes;
}

void expect_t1_only_under_the_threshold(const ExperimentRun& run) {
    for (const FrameRecord& r : run.records)
        for (const auto& t : r.transitions)
            if (t.name == "t1") {
                ASSERT_TRUE(r.uncertainty_bits.has_value()) << "frame " << r.frame;
                EXPECT_LT(*r.uncertainty_bits, HostConfig{}.switching.uncertainty_threshold) << "frame " << r.frame;
            }
}

// The observation uncertainty as in Fig. 8: after each bt it rises at the next view and then
// falls; t1 comes after a number of frames that differs between the signs (it depends on the
// distance and the noise, it is no timer); in TD_o it stays under the threshold.
void expect_the_uncertainty_curve_of_fig_8(const ExperimentRun& run) {
    const double threshold = HostConfig{}.switching.uncertainty_threshold;
    std::set<long> frames_to_t1;
    long bt = -1;
    int operating = 0, under = 0;
    for (std::size_t i = 0; i < run.records.size(); ++i) {
        const FrameRecord& r = run.records[i];
        for (const auto& t : r.transitions) {
            if (t.name == "bt") {
                bt = r.frame;
                ASSERT_LT(i + 1, run.records.size());
                const FrameRecord& next = run.records[i + 1];
                ASSERT_TRUE(r.uncertainty_bits && next.uncertainty_bits) << "frame " << r.frame;
                EXPECT_TRUE(std::isfinite(*r.uncertainty_bits)) << "frame " << r.frame;
                EXPECT_GT(*next.uncertainty_bits, *r.uncertainty_bits) << "the rise after frame " << r.frame;
            }
            if (t.name == "t1") frames_to_t1.insert(r.frame - bt);
        }
        if (r.state == State::TD_o && r.uncertainty_bits) {
            ++operating;
            under += *r.uncertainty_bits < threshold;
        }
    }
    EXPECT_GE(frames_to_t1.size(), 2u) << "t1 after the same number of frames for every sign: a timer";
    ASSERT_GT(operating, 0);
    EXPECT_GE(under, operating * 9 / 10) << under << " of " << operating << " TD_o frames under the threshold";
}

// The paper's experiment 2 (its Figs. 7 and 8): each sign found (bt), certain (t1), operated on
// and done (t2), one after another; the second is lost while the robot approaches it (the
// person stands in front of it) for more than L frames, so t2 fires in TD_o, the search resumes
// bottom-up where the sign was, and it is found again. The run ends with the task (b1). As in
// the paper's frame 45, the first sign's operation hands over to the second's observation: the
// robot looks beside the first sign and the second comes into its window (t2 bt in one frame,
// no bottom-up frame between).
TEST(Experiment, TwoVisitsTheThreeSignsInOrderHandingOverAndLosingTheSecondInOperation) {
    const ExperimentRun run = run_experiment(2);
    EXPECT_EQ(run.reached, (std::vector<std::string>{"sign 1", "sign 2", "sign 3"}));
    const std::vector<std::string> expected{"bt sign 1", "t1 sign 1", "t2 sign 1", "bt sign 2", "t1 sign 2", "t2 sign 2",
                                            "bt sign 2", "t1 sign 2", "t2 sign 2", "bt sign 3", "t1 sign 3", "t2 sign 3",
                                            "b1 sign 3"};
    EXPECT_EQ(state_changes(run), expected);
    const auto hand_over = std::find_if(run.records.begin(), run.records.end(), [](const FrameRecord& r) {
        return r.transitions.size() == 2 && r.transitions[0].name == "t2" && r.transitions[1].name == "bt";
    });
    ASSERT_NE(hand_over, run.records.end()) << "no hand-over";
    EXPECT_EQ(hand_over->transitions[0].target, "sign 1");
    EXPECT_EQ(hand_over->transitions[1].target, "sign 2");
    EXPECT_EQ(hand_over->state, State::TD_s);
    EXPECT_EQ(hand_over[-1].state, State::TD_o) << "straight from the first sign's operation";
    // The loss: L frames in TD_o without a detection of sign 2, then t2 from TD_o.
    const int L = HostConfig{}.switching.L;
    int top_down = 0, tt = 0;
    bool lost_in_operation = false;
    // A t2 is a loss where its target is found again (bt) later; else it was done.
    const auto found_later = [&](std::size_t after, const std::optional<std::string>& target) {
        return std::any_of(run.records.begin() + after + 1, run.records.end(), [&](const FrameRecord& later) {
            return std::any_of(later.transitions.begin(), later.transitions.end(),
                               [&](const auto& t) { return t.name == "bt" && t.target == target; });
        });
    };
    for (std::size_t i = 0; i < run.records.size(); ++i) {
        const FrameRecord& r = run.records[i];
        top_down += r.state == State::TD_s || r.state == State::TD_o;
        for (const auto& t : r.transitions) {
            tt += t.name == "tt";
            if (t.name != "t2" || !found_later(i, t.target)) continue;
            ASSERT_EQ(t.target, "sign 2");
            ASSERT_GT(i, static_cast<std::size_t>(L));
            lost_in_operation = true;
            EXPECT_EQ(run.records[i - L - 1].state, State::TD_o);
            for (std::size_t k = i - L; k < i; ++k) {
                EXPECT_EQ(run.records[k].state, State::TD_o) << "frame " << k;
                EXPECT_FALSE(run.records[k].uncertainty_bits.has_value()) << "frame " << k << ": sign 2 seen";
            }
        }
    }
    EXPECT_TRUE(lost_in_operation);
    EXPECT_EQ(tt, 0) << "no loss in TD_s";
    // The head turns towards the FOAs: at most 15 % of the frames bottom-up (the paper's run: 8 %).
    EXPECT_LE(100 * (static_cast<int>(run.records.size()) - top_down), 15 * static_cast<int>(run.records.size()))
        << run.records.size() - top_down << " of " << run.records.size() << " frames bottom-up";
    EXPECT_EQ(run.records.back().state, State::BU_e);
    expect_t1_only_under_the_threshold(run);
    expect_the_uncertainty_curve_of_fig_8(run);
}

TEST(Experiment, OneApproachesTheSignThenExploresTheSameWayForTheSameSeed) {
    const ExperimentRun run = run_experiment(1);
    EXPECT_EQ(run.reached, std::vector<std::string>{"sign 2"});
    const auto changes = state_changes(run);
    ASSERT_GE(changes.size(), 4u);
    EXPECT_EQ(changes.front(), "bt sign 2");
    EXPECT_EQ(changes[changes.size() - 3], "t1 sign 2");
    EXPECT_EQ(changes[changes.size() - 2], "t2 sign 2");
    EXPECT_EQ(changes.back(), "b1 sign 2");
    EXPECT_EQ(run.records.back().state, State::BU_e);
    expect_t1_only_under_the_threshold(run);

    const ExperimentRun again = run_experiment(1);
    ASSERT_EQ(again.records.size(), run.records.size());
    for (std::size_t i = 0; i < run.records.size(); ++i) {
        auto a = to_json(again.records[i]), b = to_json(run.records[i]);
        a.erase("ms"), b.erase("ms");  // timings are no part of the timeline
        EXPECT_EQ(a.dump(), b.dump()) << "frame " << i;
    }
}

TEST(Experiment, RefusesAnExperimentThatDoesNotExist) { EXPECT_THROW(Experiment({.experiment = 3}), Error); }

class DemoTest : public test::ProgramFixture {};

TEST_F(DemoTest, WritesAVideoWithTheTimelinesFramesAndASummaryThatAgrees) {
    const test::ProgramResult result = run("demo --experiment 1 --frames 40 --quiet --out " + test::quoted(out()));
    ASSERT_EQ(result.status, 0) << result.err;
    const std::vector<test::json> lines = test::json_lines(test::read_text(out() / "timeline.jsonl"));
    ASSERT_EQ(lines.size(), 40u);
    const test::json summary = test::json::parse(test::read_text(out() / "summary.json"));
    EXPECT_EQ(summary["frames"], 40);
    std::map<std::string, long> per_state;
    for (const auto& line : lines) ++per_state[line["state"].get<std::string>()];
    for (const auto& [state, count] : per_state) EXPECT_EQ(summary["frames_per_state"][state], count) << state;
    EXPECT_EQ(test::annotated_video_frames(out()), 40);
    const test::ProgramResult refused = run("demo --experiment 3 --out " + test::quoted(out()));
    EXPECT_EQ(refused.status, test::failure_status);
    EXPECT_NE(refused.err.find("--experiment"), std::string::npos) << refused.err;
}

}  // namespace
}  // namespace saccade
