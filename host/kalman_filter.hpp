#pragma once
#include <Eigen/Core>

#include "host_config.hpp"
#include "observation_uncertainty.hpp"

namespace saccade {

// A linear Kalman filter with the constant-velocity model over an N-D target position
// (x, y, scale in the image plane; x, y, z when depth is known). The state is [p; v] of
// dimension 2N, one step is one frame:
//   p ← p + v,  v ← v + a,  with a white acceleration of σ_a per axis (piecewise constant over
//   the frame: Q = σ_a² [¼I ½I; ½I I]);
//   z = p + e,  with e of σ_m per axis (R = σ_m² I).
class KalmanFilter {
public:
    // Starts from a first measurement z: p = z with σ_m, v = 0 with config.initial_velocity_sigma.
    KalmanFilter(const Eigen::VectorXd& z, const KalmanConfig& config);

    // One frame of the model: the predicted belief, prior to this frame's measurement.
    void predict();
    // Corrects the belief with measurement z (dimension N); throws saccade::Error otherwise.
    void update(const Eigen::VectorXd& z);

    const Gaussian& belief() const { return belief_; }
    Eigen::Index dimension() const { return n_; }  // N, the measured axes

private:
    Eigen::Index n_;
    Eigen::MatrixXd F_, Q_, R_;  // transition, process and measurement noise
    Gaussian belief_;
};

}  // namespace saccade
