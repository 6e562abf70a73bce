// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/state_machine.hpp"

#include <utility>

#include "saccade/error.hpp"

namespace saccade {
Mode mode_of(State state) {
    switch (state) {
        case State::BU_e: return Mode::exploring;
        case State::BU_s:
        case State::TD_s: return Mode::searching;
        case State::TD_o: return Mode::operating;
    }
    throw Error("mode_of: unknown state");
}

std::string to_string(Mode mode) {
    switch (mode) {
        case Mode::exploring: return "exploring";
        case Mode::searching: return "searching";
        case Mode::operating: return "operating";
    }
    throw Error("to_string: unknown mode");
}

std::string to_string(State state) {
    switch (state) {
        case State::BU_e: return "BU_e";
        case State::BU_s: return "BU_s";
        case State::TD_s: return "TD_s";
        case State::TD_o: return "TD_o";
    }
    throw Error("to_string: unknown state");
}

std::string to_string(Transition transition) {
    switch (transition) {
        case Transition::bt: return "bt";
        case Transition::tt: return "tt";
        case Transition::tb: return "tb";
        case Transition::t1: return "t1";
        case Transition::t2: return "t2";
        case Transition::b1: return "b1";
        case Transition::b2: return "b2";
    }
    throw Error("to_string: unknown transition");
}

std::string to_string(const TransitionEvent& event) {
    return "frame " + std::to_string(event.frame) + ": " + to_string(event.name) + " " + to_string(event.from) +
           " -> " + to_string(event.to) + ", target " + std::to_string(event.target);
}

StateMachine::StateMachine(const SwitchingConfig& config, Task task)
    : config_(config), task_(std::move(task)), state_(task_.empty() ? State::BU_e : State::BU_s) {}

std::optional<std::size_t> StateMachine::target() const {
    if (state_ == State::BU_e) return std::nullopt;
    return current_;
}

void StateMachine::fire(std::vector<TransitionEvent>& events, Transition name, State to) {
    events.push_back({name, frame_, state_, to, current_});
    state_ = to;
}

// t2 for a finished target, and what follows in the same frame: b1 when none is left, bt when
// the next one is already in view.
void StateMachine::end_operation(std::vector<TransitionEvent>& events, const FrameInput& input) {
    fire(events, Transition::t2, State::BU_s);
    if (current_ + 1 == task_.size()) {
        fire(events, Transition::b1, State::BU_e);  // reported with the task's last target
        return;
    }
    ++current_;
    if (input.next_target_visible) {
        l_ = 0;
        fire(events, Transition::bt, State::TD_s);
    }
}

void StateMachine::check(const FrameInput& input) const {
    if (!input.new_task) return;
    const std::string where = "state machine, frame " + std::to_string(frame_);
    if (input.new_task->empty()) throw Error(where + ": a new task without targets");
    if (state_ != State::BU_e)
        throw Error(where + ": a new task arrived in " + to_string(state_) +
                    "; Fig. 2 accepts one only in BU_e (b2), after the current task");
}

std::vector<TransitionEvent> StateMachine::step(const FrameInput& input) {
    check(input);
    std::vector<TransitionEvent> events;
    switch (state_) {
        case State::BU_e:
            if (input.new_task) {
                task_ = *input.new_task;
                current_ = 0;
                fire(events, Transition::b2, State::BU_s);
            }
            break;
        case State::BU_s:
            if (input.target_detected) {
                l_ = 0;
                fire(events, Transition::bt, State::TD_s);
            }
            break;
        case State::TD_s:
            if (input.target_detected) {
                l_ = 0;
                if (input.uncertainty_bits < config_.uncertainty_threshold) fire(events, Transition::t1, State::TD_o);
            } else {
                ++l_;
                if (l_ <= config_.L) fire(events, Transition::tt, State::TD_s);
                else fire(events, Transition::tb, State::BU_s);
            }
            break;
        case State::TD_o:
            // Done takes precedence: a target passed by at the end of its operation is not lost.
            if (input.operation_done) {
                end_operation(events, input);
            } else if (input.target_detected) {
                l_ = 0;
            } else if (++l_ > config_.L) {
                // Lost for more than L frames, as tb in TD_s: a frame or two without the target
                // (a passer-by, a missed detection) does not end the operation.
                fire(events, Transition::t2, State::BU_s);
            }
            break;
    }
    ++frame_;
    return events;
}

}  // namespace saccade
