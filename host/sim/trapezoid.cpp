// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/trapezoid.hpp"

#include <algorithm>
#include <cmath>

#include "saccade/error.hpp"

namespace saccade {

TrapezoidalProfile::TrapezoidalProfile(double distance, double v_max, double a_max)
    : sign_(distance < 0 ? -1.0 : 1.0), distance_(std::abs(distance)), a_max_(a_max) {
    if (!(v_max > 0) || !(a_max > 0)) throw Error("a trapezoidal profile needs v_max > 0 and a_max > 0");
    v_peak_ = std::min(v_max, std::sqrt(distance_ * a_max));  // a triangle when v_max is out of reach
    t_ramp_ = v_peak_ / a_max;
    duration_ = v_peak_ > 0 ? t_ramp_ + distance_ / v_peak_ : 0.0;
}

double TrapezoidalProfile::position(double t) const {
    t = std::clamp(t, 0.0, duration_);
    const double to_end = duration_ - t;
    double s;
    if (t < t_ramp_)
        s = 0.5 * a_max_ * t * t;
    else if (to_end < t_ramp_)
        s = distance_ - 0.5 * a_max_ * to_end * to_end;
    else
        s = 0.5 * a_max_ * t_ramp_ * t_ramp_ + v_peak_ * (t - t_ramp_);
    return sign_ * s;
}

double TrapezoidalProfile::velocity(double t) const {
    if (t <= 0 || t >= duration_) return 0.0;
    return sign_ * std::min({v_peak_, a_max_ * t, a_max_ * (duration_ - t)});
}

}  // namespace saccade
