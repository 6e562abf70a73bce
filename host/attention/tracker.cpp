// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/tracker.hpp"

#include "saccade/error.hpp"

namespace saccade {

namespace {

Gaussian prior_at(const Eigen::VectorXd& z, const KalmanConfig& config) {
    const Eigen::Index n = z.size();
    Gaussian prior{Eigen::VectorXd::Zero(2 * n), Eigen::MatrixXd::Zero(2 * n, 2 * n)};
    prior.mean.head(n) = z;
    prior.covariance.diagonal().head(n).setConstant(double(config.initial_position_sigma) * config.initial_position_sigma);
    prior.covariance.diagonal().tail(n).setConstant(double(config.initial_velocity_sigma) * config.initial_velocity_sigma);
    return prior;
}

}  // namespace

Eigen::MatrixXd measurement_covariance(const KalmanConfig& config, Eigen::Index axes) {
    const double r = double(config.measurement_sigma) * config.measurement_sigma;
    return r * Eigen::MatrixXd::Identity(axes, axes);
}

double Tracker::observe(const Eigen::VectorXd& z) { return observe(z, measurement_covariance(config_, z.size())); }

double Tracker::observe(const Eigen::VectorXd& z, const Eigen::MatrixXd& R) {
    if (filter_) filter_->predict();
    else filter_.emplace(prior_at(z, config_), config_);
    const Gaussian predicted = filter_->belief();
    filter_->update(z, R);
    return kl_divergence_bits(filter_->belief(), predicted);
}

void Tracker::coast() {
    if (filter_) filter_->predict();
}

const Gaussian& Tracker::belief() const {
    if (!filter_) throw Error("tracker: no belief before the first detection");
    return filter_->belief();
}

}  // namespace saccade
