// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// GLSL twins of src/special_functions.hpp for the surprise pass, in float.

// lnΓ(x), x > 0: Lanczos (g = 7, 9 terms), branch-free; below 1 through lnΓ(x) = lnΓ(x+1) − ln x,
// where the series would lose its accuracy.
float ln_gamma(float x) {
    const bool shift = x < 1.0;
    const float z = (shift ? x + 1.0 : x) - 1.0;
    float a = 0.99999999999980993;
    a += 676.5203681218851 / (z + 1.0);
    a += -1259.1392167224028 / (z + 2.0);
    a += 771.32342877765313 / (z + 3.0);
    a += -176.61502916214059 / (z + 4.0);
    a += 12.507343278686905 / (z + 5.0);
    a += -0.13857109526572012 / (z + 6.0);
    a += 9.9843695780195716e-6 / (z + 7.0);
    a += 1.5056327351493116e-7 / (z + 8.0);
    const float t = z + 7.5;
    const float half_ln_two_pi = 0.91893853320467274;
    return half_ln_two_pi + (z + 0.5) * log(t) - t + log(a) - (shift ? log(x) : 0.0);
}

// ψ(x), x > 0: the recurrence ψ(x) = ψ(x+1) − 1/x up to x ≥ 6, then the asymptotic series (its
// first omitted term is below 1e-10 there, under float rounding).
float digamma(float x) {
    float result = 0.0;
    while (x < 6.0) {
        result -= 1.0 / x;
        x += 1.0;
    }
    const float f = 1.0 / (x * x);
    const float series = f * (1.0 / 12.0 - f * (1.0 / 120.0 - f * (1.0 / 252.0 - f * (1.0 / 240.0 - f * (1.0 / 132.0)))));
    return result + log(x) - 0.5 / x - series;
}

// KL(Gamma(α′, β′) ‖ Gamma(α, β)) in nats (gamma_kl) and the paper's printed eq. 6
// (gamma_kl_as_printed), which has −α where −α′ belongs.
float gamma_kl(float alpha1, float beta1, float alpha0, float beta0) {
    return (alpha1 - alpha0) * digamma(alpha1) - ln_gamma(alpha1) + ln_gamma(alpha0) + alpha0 * log(beta1 / beta0) +
           alpha1 * (beta0 - beta1) / beta1;
}

float gamma_kl_as_printed(float alpha1, float beta1, float alpha0, float beta0) {
    return -alpha0 + alpha0 * log(beta1 / beta0) + ln_gamma(alpha0) - ln_gamma(alpha1) + beta0 * alpha1 / beta1 +
           (alpha1 - alpha0) * digamma(alpha1);
}
