// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/motion.hpp"

#include <algorithm>
#include <cmath>

namespace saccade {

namespace {

// One axis towards its goal at most rate·dt; true if it moved.
bool approach(double& value, double goal, double step) {
    const double d = std::clamp(goal - value, -step, step);
    value += d;
    return std::abs(d) > 1e-9;
}

}  // namespace

bool HeadControl::step(RobotState& robot, double dt, const MotionLimits& limits) {
    if (!goal_) return false;
    const double rate = pursuit_ ? limits.pursuit_rate : limits.head_rate;
    const bool panned = approach(robot.pan, goal_->first, rate * dt);
    const bool tilted = approach(robot.tilt, goal_->second, rate * dt);
    if (!panned && !tilted) goal_.reset();
    return panned || tilted;
}

bool BaseControl::step(RobotState& robot, double dt, const MotionLimits& limits) {
    if (!current_) {
        if (queue_.empty()) return false;
        const Move move = queue_.front();
        queue_.pop_front();
        const bool turning = move.kind == Kind::turn;
        current_ = Running{move, TrapezoidalProfile(move.amount, turning ? limits.turn_speed : limits.linear_speed,
                                                    turning ? limits.turn_acceleration : limits.linear_acceleration)};
    }
    Running& r = *current_;
    r.t += dt;
    const double now = r.profile.position(r.t);
    const double delta = now - r.done;
    r.done = now;
    if (r.move.kind == Kind::turn) {
        robot.heading += delta;
        robot.pan -= delta;  // the head keeps looking where it looked while the base turns under it
    } else {
        robot.x += delta * std::cos(robot.heading);
        robot.y += delta * std::sin(robot.heading);
    }
    if (r.t >= r.profile.duration()) current_.reset();
    return std::abs(delta) > 1e-12;
}

}  // namespace saccade
