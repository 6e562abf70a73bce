// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/passes.hpp"
#include "special_functions.hpp"

namespace saccade::cpu {

namespace {

float kl_bits(const SurpriseConfig& config, float alpha1, float beta1, float alpha0, float beta0) {
    const float nats = config.formula == SurpriseFormula::exact ? gamma_kl(alpha1, beta1, alpha0, beta0)
                                                                : gamma_kl_as_printed(alpha1, beta1, alpha0, beta0);
    return nats_to_bits(nats);
}

// n = N1D(λ) = λ / max(S) ∈ [0, 1]; all zero for an empty map.
void normalise_1d(const cv::Mat& S, cv::Mat& n) {
    double hi = 0;
    cv::minMaxLoc(S, nullptr, &hi);
    S.convertTo(n, CV_32F, hi > 0 ? 1.0 / hi : 0.0);
}

// Paper mode (eqs. 2–6): the beliefs restart from A, B at every frame.
void surprise_paper(const cv::Mat& n, const SurpriseConfig& config, SurpriseState& state, cv::Mat& LS) {
    const float beta0 = config.xi * config.B + 1.0f;
    const float beta1 = config.xi * beta0 + 1.0f;
    for (int y = 0; y < n.rows; ++y) {
        const float* now = n.ptr<float>(y);
        const float* before = state.n.ptr<float>(y);
        float* out = LS.ptr<float>(y);
        for (int x = 0; x < n.cols; ++x) {
            const float alpha0 = config.A + before[x];
            out[x] = kl_bits(config, alpha0 + now[x], beta1, alpha0, beta0);
        }
    }
    cv::swap(state.n, state.n_now);
}

// Accumulate mode: the belief carries over, both parameters forgetting with ξ, α towards the
// prior's A: without it α of a pixel that stays dark tends to 0, where lnΓ(α) ≈ −ln α makes a
// flicker of a thousandth of the map's maximum there tens of bits of surprise.
void surprise_accumulate(const cv::Mat& n, const SurpriseConfig& config, SurpriseState& state, cv::Mat& LS) {
    const float towards_prior = (1.0f - config.xi) * config.A;
    for (int y = 0; y < n.rows; ++y) {
        const float* now = n.ptr<float>(y);
        float* alpha = state.alpha.ptr<float>(y);
        float* beta = state.beta.ptr<float>(y);
        float* out = LS.ptr<float>(y);
        for (int x = 0; x < n.cols; ++x) {
            const float alpha1 = config.xi * alpha[x] + towards_prior + now[x];
            const float beta1 = config.xi * beta[x] + 1.0f;
            out[x] = kl_bits(config, alpha1, beta1, alpha[x], beta[x]);
            alpha[x] = alpha1;
            beta[x] = beta1;
        }
    }
}

// The first frame: no belief to compare with; LS = 0 and the belief of eq. 2 is formed.
void prime(const cv::Mat& n, const SurpriseConfig& config, SurpriseState& state) {
    n.copyTo(state.n);
    state.alpha.create(n.size(), CV_32F);
    state.beta.create(n.size(), CV_32F);
    cv::add(n, cv::Scalar(config.A), state.alpha);
    state.beta.setTo(config.xi * config.B + 1.0f);
    state.primed = true;
}

}  // namespace

void surprise(const cv::Mat& S, const SurpriseConfig& config, SurpriseState& state, cv::Mat& LS) {
    CV_Assert(S.type() == CV_32F);
    LS.create(S.size(), CV_32F);
    cv::Mat& n = state.n_now;
    normalise_1d(S, n);
    if (!state.primed || state.n.size() != S.size()) {
        prime(n, config, state);
        LS.setTo(0);
        return;
    }
    if (config.memory == SurpriseMemory::paper)
        surprise_paper(n, config, state, LS);
    else
        surprise_accumulate(n, config, state, LS);
}

}  // namespace saccade::cpu
