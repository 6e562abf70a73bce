// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <Eigen/Core>

namespace saccade {

// A Gaussian belief N(μ, Σ) over the task state, eq. (7) of the main paper.
struct Gaussian {
    Eigen::VectorXd mean;        // μ
    Eigen::MatrixXd covariance;  // Σ (R_x in the paper), symmetric positive definite
};

// KL(p0 ‖ p1) in bits, the closed form of eq. (8) for Gaussians:
// ½[tr(Σ1⁻¹Σ0) + (μ1−μ0)ᵀΣ1⁻¹(μ1−μ0) − k + ln(det Σ1 / det Σ0)] / ln 2.
// The observation uncertainty is KL(updated ‖ predicted). Throws saccade::Error when the
// dimensions differ or a covariance is not positive definite.
double kl_divergence_bits(const Gaussian& p0, const Gaussian& p1);

}  // namespace saccade
