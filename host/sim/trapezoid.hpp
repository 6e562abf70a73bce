// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace saccade {

// A trapezoidal velocity profile over a distance (metres or radians): accelerate at a_max, cruise
// at v_max, decelerate at a_max, from rest to rest; a triangle when the distance is too short to
// reach v_max. After the unicycle trajectory planning of the second paper in
// 000_975869842714e0a8.txt: bounded velocity and acceleration.
class TrapezoidalProfile {
public:
    TrapezoidalProfile(double distance, double v_max, double a_max);  // distance may be negative
    double duration() const { return duration_; }
    double position(double t) const;  // from 0 to distance, clamped outside [0, duration]
    double velocity(double t) const;

private:
    double sign_, distance_, v_peak_, a_max_, t_ramp_, duration_;
};

}  // namespace saccade
