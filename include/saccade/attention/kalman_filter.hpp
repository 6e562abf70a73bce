// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <Eigen/Core>

#include "saccade/attention/host_config.hpp"
#include "saccade/attention/observation_uncertainty.hpp"

namespace saccade {

// A linear Kalman filter with the constant-velocity model over an N-D target position
// (x, y, scale in the image plane; x, y, z when depth is known). The state is [p; v] of
// dimension 2N, one step is one frame:
//   p ← p + v,  v ← v + a,  with a white acceleration of σ_a per axis (piecewise constant over
//   the frame: Q = σ_a² [¼I ½I; ½I I]);
//   z = p + e,  with e ~ N(0, R), R given with each measurement.
class KalmanFilter {
public:
    // Starts from the belief before any measurement (dimension 2N); σ_a from the config.
    KalmanFilter(const Gaussian& prior, const KalmanConfig& config);

    // One frame of the model: the predicted belief, prior to this frame's measurement.
    void predict();
    // Corrects the belief with measurement z (dimension N) of covariance R (N × N); throws
    // saccade::Error for other dimensions.
    void update(const Eigen::VectorXd& z, const Eigen::MatrixXd& R);

    const Gaussian& belief() const { return belief_; }
    Eigen::Index dimension() const { return n_; }  // N, the measured axes

private:
    Eigen::Index n_;
    Eigen::MatrixXd F_, Q_;  // transition and process noise
    Gaussian belief_;
};

}  // namespace saccade
