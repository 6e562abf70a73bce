// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/kalman_filter.hpp"

#include <string>

#include <Eigen/Cholesky>

#include "saccade/error.hpp"

namespace saccade {

KalmanFilter::KalmanFilter(const Gaussian& prior, const KalmanConfig& config)
    : n_(prior.mean.size() / 2), belief_(prior) {
    if (n_ < 1 || prior.mean.size() != 2 * n_ || prior.covariance.rows() != 2 * n_ || prior.covariance.cols() != 2 * n_)
        throw Error("Kalman filter: the prior is not a belief over [position; velocity]");
    const auto I = Eigen::MatrixXd::Identity(n_, n_);
    const double q = double(config.acceleration_sigma) * config.acceleration_sigma;
    F_ = Eigen::MatrixXd::Identity(2 * n_, 2 * n_);
    F_.topRightCorner(n_, n_) = I;
    Q_.resize(2 * n_, 2 * n_);
    Q_ << 0.25 * q * I, 0.5 * q * I, 0.5 * q * I, q * I;
}

void KalmanFilter::predict() {
    belief_.mean = F_ * belief_.mean;
    belief_.covariance = F_ * belief_.covariance * F_.transpose() + Q_;
}

void KalmanFilter::update(const Eigen::VectorXd& z, const Eigen::MatrixXd& R) {
    if (z.size() != n_ || R.rows() != n_ || R.cols() != n_)
        throw Error("Kalman filter: a measurement of " + std::to_string(z.size()) + " axes (covariance " +
                    std::to_string(R.rows()) + " x " + std::to_string(R.cols()) + ") for a track of " + std::to_string(n_));
    // H = [I 0] picks the position, so H·x and H·P·Hᵀ are blocks.
    const Eigen::MatrixXd& P = belief_.covariance;
    const Eigen::MatrixXd PHt = P.leftCols(n_);
    const Eigen::MatrixXd S = P.topLeftCorner(n_, n_) + R;
    const Eigen::MatrixXd K = S.ldlt().solve(PHt.transpose()).transpose();
    const Eigen::VectorXd innovation = z - belief_.mean.head(n_);
    belief_.mean += K * innovation;
    // Joseph form: stays symmetric positive definite under rounding, which the KL's Cholesky
    // factorisation needs after hundreds of frames.
    Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(2 * n_, 2 * n_);
    IKH.leftCols(n_) -= K;
    belief_.covariance = IKH * P * IKH.transpose() + K * R * K.transpose();
}

}  // namespace saccade
