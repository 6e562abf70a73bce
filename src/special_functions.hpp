// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// lnΓ, ψ and the Gamma KL of the surprise pass, templated so that tests can run them in double.
// shaders/surprise.comp carries the GLSL twins of these.
#include <cmath>
#include <numbers>

namespace saccade {

// ψ(x) for x > 0: the recurrence ψ(x) = ψ(x+1) − 1/x up to x ≥ 10, then the asymptotic series
// (its first omitted term is below 1e-13 there).
template <class T>
T digamma(T x) {
    T result = 0;
    while (x < T(10)) {
        result -= T(1) / x;
        x += T(1);
    }
    const T f = T(1) / (x * x);
    const T series = f * (T(1) / 12 - f * (T(1) / 120 - f * (T(1) / 252 - f * (T(1) / 240 - f * (T(1) / 132)))));
    return result + std::log(x) - T(0.5) / x - series;
}

// KL(Gamma(α′, β′) ‖ Gamma(α, β)) in nats, shape α and inverse scale (rate) β:
// (α′−α)ψ(α′) − lnΓ(α′) + lnΓ(α) + α·ln(β′/β) + α′(β−β′)/β′.
template <class T>
T gamma_kl(T alpha1, T beta1, T alpha0, T beta0) {
    return (alpha1 - alpha0) * digamma(alpha1) - std::lgamma(alpha1) + std::lgamma(alpha0) +
           alpha0 * std::log(beta1 / beta0) + alpha1 * (beta0 - beta1) / beta1;
}

// The paper's eq. 6 as printed, term by term: −α + α·ln(β′/β) + ln(Γ(α)/Γ(α′)) + β·α′/β′ +
// (α′−α)ψ(α′). Its −α stands where the exact form has −α′, so it exceeds the KL by α′ − α.
template <class T>
T gamma_kl_as_printed(T alpha1, T beta1, T alpha0, T beta0) {
    return -alpha0 + alpha0 * std::log(beta1 / beta0) + std::lgamma(alpha0) - std::lgamma(alpha1) +
           beta0 * alpha1 / beta1 + (alpha1 - alpha0) * digamma(alpha1);
}

template <class T>
constexpr T nats_to_bits(T nats) {
    return nats / std::numbers::ln2_v<T>;
}

}  // namespace saccade
