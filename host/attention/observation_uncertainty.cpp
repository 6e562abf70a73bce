// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/attention/observation_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Cholesky>

#include "saccade/error.hpp"

namespace saccade {
namespace {

// Cholesky factor L of Σ = L·Lᵀ: it gives the inverse products and the log-determinant
// without forming Σ⁻¹, which keeps the result accurate for the nearly singular covariances of
// a converged filter.
Eigen::LLT<Eigen::MatrixXd> factor(const Eigen::MatrixXd& covariance, const char* which) {
    Eigen::LLT<Eigen::MatrixXd> llt(covariance);
    if (llt.info() != Eigen::Success)
        throw Error(std::string("observation uncertainty: the covariance of ") + which +
                    " is not positive definite");
    return llt;
}

double log_determinant(const Eigen::LLT<Eigen::MatrixXd>& llt) {
    return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
}

}  // namespace

double kl_divergence_bits(const Gaussian& p0, const Gaussian& p1) {
    const Eigen::Index k = p0.mean.size();
    if (p1.mean.size() != k || p0.covariance.rows() != k || p0.covariance.cols() != k ||
        p1.covariance.rows() != k || p1.covariance.cols() != k)
        throw Error("observation uncertainty: the two Gaussians differ in dimension");
    const auto llt0 = factor(p0.covariance, "p0");
    const auto llt1 = factor(p1.covariance, "p1");

    // tr(Σ1⁻¹Σ0) = ‖L1⁻¹L0‖²_F and (μ1−μ0)ᵀΣ1⁻¹(μ1−μ0) = ‖L1⁻¹(μ1−μ0)‖².
    const Eigen::MatrixXd l0 = llt0.matrixL();
    const double trace = llt1.matrixL().solve(l0).squaredNorm();
    const double mahalanobis = llt1.matrixL().solve(p1.mean - p0.mean).squaredNorm();
    const double nats =
        0.5 * (trace + mahalanobis - static_cast<double>(k) + log_determinant(llt1) - log_determinant(llt0));
    // KL ≥ 0; rounding can leave −1e-16 for equal Gaussians.
    return std::max(0.0, nats / std::numbers::ln2);
}

}  // namespace saccade
