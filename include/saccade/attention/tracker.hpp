// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <optional>

#include <Eigen/Core>

#include "saccade/attention/host_config.hpp"
#include "saccade/attention/kalman_filter.hpp"

namespace saccade {

// σ_m² I over `axes` axes: the covariance of a measurement whose detector gives none.
Eigen::MatrixXd measurement_covariance(const KalmanConfig& config, Eigen::Index axes);

// The track of the current target and its observation uncertainty (Sec. III-C of the main
// paper): each frame with a detection, the belief predicted from the last frame (the prior) is
// updated with the measurement (the posterior), and the uncertainty is KL(posterior ‖ prior)
// in bits. Repeated views of a target that behaves as the model expects change the belief
// less and less, so the uncertainty falls; a surprise (a jump) raises it.
class Tracker {
public:
    explicit Tracker(const KalmanConfig& config) : config_(config) {}

    // A detection z this frame with its covariance R (σ_m² I of the config without one); returns
    // KL(updated ‖ predicted) in bits. The first starts the track from the stated prior
    // N([z; 0], diag(σ_p0² I, σ_v0² I)) of the config's initial sigmas: before it the target was
    // known only to be near where the detector found it, moving less than σ_v0 a frame. Its
    // uncertainty is the KL of that first update; the next ones, which first tell the velocity,
    // inform more, and then less and less (the rise and fall of the paper's Fig. 8).
    double observe(const Eigen::VectorXd& z);
    double observe(const Eigen::VectorXd& z, const Eigen::MatrixXd& R);
    // A frame without a detection: the belief follows the model and grows less certain.
    // No uncertainty is defined for it. Does nothing before the first detection.
    void coast();
    // A new target: the next detection starts a new track.
    void reset() { filter_.reset(); }

    bool tracking() const { return filter_.has_value(); }
    // The belief over [position; velocity]; only while tracking().
    const Gaussian& belief() const;

private:
    KalmanConfig config_;
    std::optional<KalmanFilter> filter_;
};

}  // namespace saccade
