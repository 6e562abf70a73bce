// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// How the simulated robot moves: the head turns at a bounded rate towards where it is told to
// look; the base runs a queue of moves (turn on the spot, drive straight), each with a
// trapezoidal velocity profile.
#include <deque>
#include <optional>

#include "sim/robot.hpp"
#include "sim/trapezoid.hpp"

namespace saccade {

struct MotionLimits {
    double head_rate = 1.5;        // rad/s, pan and tilt each, for saccades
    double pursuit_rate = 0.25;    // rad/s while the head follows a target: it stays in the top-down window
    double linear_speed = 1.0;     // m/s, a brisk walk
    double linear_acceleration = 0.5;  // m/s²
    double turn_speed = 1.0;       // rad/s
    double turn_acceleration = 1.5;    // rad/s²
};

class HeadControl {
public:
    void look_at(double pan, double tilt) { goal_ = {pan, tilt}, pursuit_ = false; }
    void follow(double pan, double tilt) { goal_ = {pan, tilt}, pursuit_ = true; }
    void stop() { goal_.reset(); }
    // Turns the head towards the goal; true while it moved this step.
    bool step(RobotState& robot, double dt, const MotionLimits& limits);

private:
    std::optional<std::pair<double, double>> goal_;
    bool pursuit_ = false;
};

class BaseControl {
public:
    void turn(double radians) { queue_.push_back({Kind::turn, radians}); }
    void drive(double metres) { queue_.push_back({Kind::drive, metres}); }
    bool busy() const { return !queue_.empty() || current_.has_value(); }
    void stop() {  // at once: the simulated base has no momentum to shed
        queue_.clear();
        current_.reset();
    }
    // Advances the current move; true while the base moved this step.
    bool step(RobotState& robot, double dt, const MotionLimits& limits);

private:
    enum class Kind { turn, drive };
    struct Move {
        Kind kind;
        double amount;
    };
    struct Running {
        Move move;
        TrapezoidalProfile profile;
        double t = 0, done = 0;  // time into the move, and the part of it already applied
    };
    std::deque<Move> queue_;
    std::optional<Running> current_;
};

}  // namespace saccade
