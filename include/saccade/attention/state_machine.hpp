// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "saccade/attention/host_config.hpp"

namespace saccade {

// The autonomous switching of attention of the main paper (Sec. III-C, Fig. 2): pure logic,
// one step per frame, no images.

enum class Mode { exploring, searching, operating };
// Bottom-up exploring, bottom-up searching, top-down searching, top-down operating.
enum class State { BU_e, BU_s, TD_s, TD_o };
// The seven transitions of Fig. 2, by the paper's names:
//   bt  BU_s → TD_s  the current target is found in the FOA
//   tt  TD_s → TD_s  the target is lost for l ≤ L frames: keep looking at its last region
//   tb  TD_s → BU_s  lost for l > L frames: search bottom-up again
//   t1  TD_s → TD_o  the observation uncertainty is below the threshold: operate
//   t2  TD_o → BU_s  the target's operation is done, or it is lost for l > L frames (while l ≤ L
//                    the machine stays in TD_o: Fig. 2 names no transition for it)
//   b1  BU_s → BU_e  the whole task is accomplished
//   b2  BU_e → BU_s  a new task arrives
enum class Transition { bt, tt, tb, t1, t2, b1, b2 };

Mode mode_of(State state);
std::string to_string(Mode mode);
std::string to_string(State state);
std::string to_string(Transition transition);

// A task is the ordered list of its targets (names the detectors know).
using Task = std::vector<std::string>;

// What the host knows at one frame.
struct FrameInput {
    bool target_detected = false;  // the current target is found in the FOA
    // The observation uncertainty of this frame's detection; read only where target_detected.
    double uncertainty_bits = std::numeric_limits<double>::infinity();
    bool operation_done = false;       // TD_o: the operation on the current target is finished
    bool next_target_visible = false;  // the task's next target is found in the top-down window
    std::optional<Task> new_task;      // a task arrives; accepted only in BU_e (b2)
};

struct TransitionEvent {
    Transition name;
    long frame;          // the step it fired in, counting from 0
    State from, to;
    std::size_t target;  // index in the task of the target it concerns
};

// The log line of a transition: `frame 24: bt BU_s -> TD_s, target 0`.
std::string to_string(const TransitionEvent& event);

class StateMachine {
public:
    // With a task the machine starts searching for its first target (BU_s); with an empty one
    // it explores (BU_e) until a task arrives.
    explicit StateMachine(const SwitchingConfig& config, Task task = {});

    // One frame: the transitions that fired, in order. Mostly none or one; two where the end of
    // an operation leads on at once: t2 then b1 when it was the task's last target, t2 then bt
    // when the next target is already visible (the paper's experiment 2: from TD_o straight to
    // TD_s for the next target, without a frame of bottom-up search).
    // Throws saccade::Error for a new task outside BU_e (Fig. 2 has no transition for it) or
    // without targets.
    std::vector<TransitionEvent> step(const FrameInput& input);
    // Throws what step(input) would throw, without stepping: for a caller that must not act on
    // a frame the machine refuses.
    void check(const FrameInput& input) const;

    State state() const { return state_; }
    Mode mode() const { return mode_of(state_); }
    const Task& task() const { return task_; }
    // The target searched for or operated on; none in BU_e.
    std::optional<std::size_t> target() const;
    int frames_lost() const { return l_; }  // l: consecutive frames without the target in TD_s or TD_o
    long frame() const { return frame_; }   // the steps taken

private:
    void fire(std::vector<TransitionEvent>& events, Transition name, State to);
    void end_operation(std::vector<TransitionEvent>& events, const FrameInput& input);

    SwitchingConfig config_;
    Task task_;
    std::size_t current_ = 0;  // index of the current target in task_
    State state_;
    int l_ = 0;
    long frame_ = 0;
};

}  // namespace saccade
