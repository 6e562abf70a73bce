// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The switching of Fig. 2 of the main paper from scripted runs: each transition, when it fires
// and when it must not, and a whole task as in the paper's experiment 2.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "saccade/error.hpp"
#include "saccade/attention/state_machine.hpp"

namespace saccade {
namespace {

// Frame inputs of a script.
FrameInput seen(double bits = 1.0) { return {.target_detected = true, .uncertainty_bits = bits}; }
FrameInput lost() { return {}; }
FrameInput done(bool next_visible = false) {
    return {.target_detected = true, .operation_done = true, .next_target_visible = next_visible};
}
FrameInput arrives(Task task) { return {.new_task = std::move(task)}; }

constexpr double certain = 0.05;  // bits, below the default threshold of 0.12

// Runs the inputs in order and returns every transition fired.
std::vector<TransitionEvent> run(StateMachine& machine, const std::vector<FrameInput>& script) {
    std::vector<TransitionEvent> log;
    for (const FrameInput& input : script)
        for (const TransitionEvent& event : machine.step(input)) log.push_back(event);
    return log;
}

std::string names(const std::vector<TransitionEvent>& log) {
    std::string text;
    for (const TransitionEvent& e : log) text += (text.empty() ? "" : " ") + to_string(e.name);
    return text;
}

void expect_event(const TransitionEvent& e, Transition name, long frame, State from, State to, std::size_t target) {
    EXPECT_EQ(e.name, name) << to_string(e.name);
    EXPECT_EQ(e.frame, frame) << to_string(e.name);
    EXPECT_EQ(e.from, from) << to_string(e.name);
    EXPECT_EQ(e.to, to) << to_string(e.name);
    EXPECT_EQ(e.target, target) << to_string(e.name);
}

SwitchingConfig with_L(int L) {
    SwitchingConfig config;
    config.L = L;
    return config;
}

TEST(StateMachine, StartsSearchingWithATaskAndExploringWithout) {
    const StateMachine searching({}, {"blue sign"});
    EXPECT_EQ(searching.state(), State::BU_s);
    EXPECT_EQ(searching.mode(), Mode::searching);
    EXPECT_EQ(searching.target(), 0u);
    const StateMachine exploring({});
    EXPECT_EQ(exploring.state(), State::BU_e);
    EXPECT_EQ(exploring.mode(), Mode::exploring);
    EXPECT_FALSE(exploring.target());
    EXPECT_EQ(mode_of(State::TD_s), Mode::searching);
    EXPECT_EQ(mode_of(State::TD_o), Mode::operating);
    EXPECT_EQ(to_string(State::TD_o), "TD_o");
    EXPECT_EQ(to_string(Mode::operating), "operating");
}

TEST(StateMachine, BtWhenTheTargetIsFoundInTheFoa) {
    StateMachine machine({}, {"blue sign"});
    const auto log = run(machine, {lost(), lost(), lost(), seen()});
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::bt, 3, State::BU_s, State::TD_s, 0);
    EXPECT_EQ(machine.state(), State::TD_s);
    EXPECT_EQ(machine.frame(), 4);
    EXPECT_EQ(to_string(log[0]), "frame 3: bt BU_s -> TD_s, target 0");
}

TEST(StateMachine, TtWhileLostForAtMostLFramesThenTb) {
    StateMachine machine(with_L(3), {"blue sign"});
    auto log = run(machine, {seen(), lost(), lost(), lost()});
    EXPECT_EQ(names(log), "bt tt tt tt");
    expect_event(log[3], Transition::tt, 3, State::TD_s, State::TD_s, 0);
    EXPECT_EQ(machine.frames_lost(), 3);
    EXPECT_EQ(machine.state(), State::TD_s);
    log = machine.step(lost());  // l = 4 > L
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::tb, 4, State::TD_s, State::BU_s, 0);
    EXPECT_EQ(machine.state(), State::BU_s);
}

TEST(StateMachine, RedetectionWithinLRestartsTheCount) {
    StateMachine machine(with_L(2), {"blue sign"});
    const auto log = run(machine, {seen(), lost(), lost(), seen(), lost(), lost()});
    EXPECT_EQ(names(log), "bt tt tt tt tt");
    EXPECT_EQ(machine.state(), State::TD_s);
    EXPECT_EQ(machine.frames_lost(), 2);
}

TEST(StateMachine, LZeroGivesUpAtTheFirstLostFrame) {
    StateMachine machine(with_L(0), {"blue sign"});
    EXPECT_EQ(names(run(machine, {seen(), lost()})), "bt tb");
}

TEST(StateMachine, T1OnlyWhenTheDetectionIsBelowTheThreshold) {
    StateMachine machine({}, {"blue sign"});
    // At the threshold is not below it; an undetected target's bits are not read.
    auto log = run(machine, {seen(), seen(0.5), seen(0.12), seen(0.13), {.uncertainty_bits = certain}});
    EXPECT_EQ(names(log), "bt tt");
    EXPECT_EQ(machine.state(), State::TD_s);
    log = machine.step(seen(0.11));
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::t1, 5, State::TD_s, State::TD_o, 0);
    EXPECT_EQ(machine.mode(), Mode::operating);
}

TEST(StateMachine, T1FollowsTheConfiguredThreshold) {
    SwitchingConfig config;
    config.uncertainty_threshold = 0.5f;
    StateMachine machine(config, {"blue sign"});
    EXPECT_EQ(names(run(machine, {seen(), seen(0.6), seen(0.4)})), "bt t1");
}

TEST(StateMachine, T2WhenTheOperationIsDoneMovesToTheNextTarget) {
    StateMachine machine({}, {"blue sign", "red sign"});
    run(machine, {seen(), seen(certain)});
    ASSERT_EQ(machine.state(), State::TD_o);
    auto log = run(machine, {seen(), seen()});
    EXPECT_TRUE(log.empty());  // operating while the target is in view
    log = machine.step(done());
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::t2, 4, State::TD_o, State::BU_s, 0);
    EXPECT_EQ(machine.state(), State::BU_s);
    EXPECT_EQ(machine.target(), 1u);
}

// A short loss in TD_o (a passer-by, a missed detection) keeps the operation.
TEST(StateMachine, ALossOfAtMostLFramesInTdoKeepsOperating) {
    StateMachine machine(with_L(3), {"blue sign", "red sign"});
    run(machine, {seen(), seen(certain)});
    ASSERT_EQ(machine.state(), State::TD_o);
    EXPECT_TRUE(run(machine, {lost(), lost(), lost()}).empty());
    EXPECT_EQ(machine.state(), State::TD_o);
    EXPECT_EQ(machine.frames_lost(), 3);
    EXPECT_TRUE(machine.step(seen()).empty());  // found again: the count restarts
    EXPECT_EQ(machine.frames_lost(), 0);
    EXPECT_TRUE(run(machine, {lost(), lost(), lost()}).empty());
    EXPECT_EQ(machine.state(), State::TD_o);
    EXPECT_EQ(names(run(machine, {done()})), "t2") << "done while lost is still done";
    EXPECT_EQ(machine.target(), 1u);
}

// Lost for more than L frames in TD_o: t2 at the (L+1)-th, and the target is searched again.
TEST(StateMachine, T2WhenTheTargetIsLostInTdoForMoreThanLFramesKeepsTheTarget) {
    StateMachine machine(with_L(3), {"blue sign", "red sign"});
    run(machine, {seen(), seen(certain)});
    EXPECT_TRUE(run(machine, {lost(), lost(), lost()}).empty());
    const auto log = machine.step(lost());
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::t2, 5, State::TD_o, State::BU_s, 0);
    EXPECT_EQ(machine.target(), 0u);
    // Found again: observed anew before operating again.
    EXPECT_EQ(names(run(machine, {seen(), seen(certain)})), "bt t1");
}

TEST(StateMachine, LZeroEndsAnOperationAtTheFirstLostFrame) {
    StateMachine machine(with_L(0), {"blue sign"});
    EXPECT_EQ(names(run(machine, {seen(), seen(certain), lost()})), "bt t1 t2");
}

TEST(StateMachine, OperationDoneOutsideTdoIsNotAnEnd) {
    StateMachine machine({}, {"blue sign"});
    EXPECT_EQ(names(run(machine, {done(), done()})), "bt");
    EXPECT_EQ(machine.state(), State::TD_s);
    EXPECT_EQ(machine.target(), 0u);
}

TEST(StateMachine, B1WhenTheLastTargetIsDone) {
    StateMachine machine({}, {"blue sign"});
    const auto log = run(machine, {seen(), seen(certain), done()});
    ASSERT_EQ(log.size(), 4u);
    expect_event(log[2], Transition::t2, 2, State::TD_o, State::BU_s, 0);
    expect_event(log[3], Transition::b1, 2, State::BU_s, State::BU_e, 0);
    EXPECT_EQ(machine.state(), State::BU_e);
    EXPECT_FALSE(machine.target());
    // Exploring: detections of nothing in particular change nothing.
    EXPECT_TRUE(run(machine, {seen(certain), done(true)}).empty());
}

TEST(StateMachine, B2WhenANewTaskArrives) {
    StateMachine machine({});
    EXPECT_TRUE(run(machine, {lost(), lost()}).empty());
    const auto log = machine.step(arrives({"green sign"}));
    ASSERT_EQ(log.size(), 1u);
    expect_event(log[0], Transition::b2, 2, State::BU_e, State::BU_s, 0);
    EXPECT_EQ(machine.task(), Task{"green sign"});
    EXPECT_EQ(machine.target(), 0u);
    // A second task while this one runs has no transition in Fig. 2.
    EXPECT_THROW(machine.step(arrives({"red sign"})), Error);
    EXPECT_EQ(machine.frame(), 3);  // the refused input is no frame
}

TEST(StateMachine, TaskWithoutTargetsIsRefused) {
    StateMachine machine({});
    EXPECT_THROW(machine.step(arrives({})), Error);
    EXPECT_EQ(machine.state(), State::BU_e);
}

TEST(StateMachine, HandOverFromTdoStraightToTdsWhenTheNextTargetIsVisible) {
    StateMachine machine({}, {"blue sign", "red sign", "green sign"});
    run(machine, {seen(), seen(certain)});
    const auto log = machine.step(done(/*next_visible=*/true));
    ASSERT_EQ(log.size(), 2u);
    expect_event(log[0], Transition::t2, 2, State::TD_o, State::BU_s, 0);
    expect_event(log[1], Transition::bt, 2, State::BU_s, State::TD_s, 1);
    EXPECT_EQ(machine.state(), State::TD_s);
    EXPECT_EQ(machine.target(), 1u);
    EXPECT_EQ(machine.frames_lost(), 0);
}

// The paper's experiment 2 (Fig. 8) in outline: three signs; the second comes into the first's
// top-down window during the operation (the hand-over), is lost while operated on for longer
// than L, searched for bottom-up and found again.
TEST(StateMachine, ThreeSignsAsInExperimentTwo) {
    StateMachine machine(with_L(2), {"first", "second", "third"});
    std::vector<FrameInput> script = {lost(), seen(), seen(0.9), seen(0.3), seen(certain),  // bt … t1
                                      seen(), done(true),                                  // t2 bt
                                      seen(0.4), seen(certain), lost(), lost(), lost(),    // t1 … t2
                                      lost(), seen(), seen(certain), done(),               // bt t1 t2
                                      seen(), seen(certain), seen(), done()};              // bt t1 t2 b1
    const auto log = run(machine, script);
    EXPECT_EQ(names(log), "bt t1 t2 bt t1 t2 bt t1 t2 bt t1 t2 b1");
    expect_event(log[5], Transition::t2, 11, State::TD_o, State::BU_s, 1);
    EXPECT_EQ(log.back().frame, 19);
    EXPECT_EQ(machine.state(), State::BU_e);
}

}  // namespace
}  // namespace saccade
