// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// surprise: local surprise LS in bits (src/cpu/surprise.cpp), one workgroup: max(S) in shared
// memory, then n = S / max(S) and the KL of the updated against the previous Gamma belief per
// pixel. The beliefs stay in the arena from frame to frame; the header says whether they exist.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"
#include "special_functions.glsl"

reduction_group_layout;
layout(push_constant) uniform Params {
    uint saliency, out_plane;
    uint n_previous, alpha, beta;  // the beliefs
    uint pixels;
    float A, B, xi;
    uint as_printed;  // surprise.formula
    uint accumulate;  // surprise.memory
} pc;

float kl_bits(float alpha1, float beta1, float alpha0, float beta0) {
    const float nats = pc.as_printed != 0u ? gamma_kl_as_printed(alpha1, beta1, alpha0, beta0)
                                           : gamma_kl(alpha1, beta1, alpha0, beta0);
    return nats / 0.693147182;  // std::numbers::ln2_v<float>
}

void main() {
    const uint l = gl_LocalInvocationIndex;
    float hi = 0.0;
    for (uint i = l; i < pc.pixels; i += normalize_group_size) hi = max(hi, ld(pc.saliency + i));
    hi = reduce_min_max(0.0, hi).y;
    const float inv = hi > 0.0 ? 1.0 / hi : 0.0;
    const bool primed = ldu(primed_word) != 0u;
    for (uint i = l; i < pc.pixels; i += normalize_group_size) {
        precise float n = ld(pc.saliency + i) * inv;
        if (!primed) {  // eq. 2: the first belief; nothing to compare with
            st(pc.n_previous + i, n);
            st(pc.alpha + i, n + pc.A);
            st(pc.beta + i, pc.xi * pc.B + 1.0);
            st(pc.out_plane + i, 0.0);
        } else if (pc.accumulate != 0u) {  // the belief carries over, forgetting with ξ towards A
            const float alpha0 = ld(pc.alpha + i), beta0 = ld(pc.beta + i);
            precise float alpha1 = pc.xi * alpha0 + (1.0 - pc.xi) * pc.A + n;
            precise float beta1 = pc.xi * beta0 + 1.0;
            st(pc.out_plane + i, kl_bits(alpha1, beta1, alpha0, beta0));
            st(pc.alpha + i, alpha1);
            st(pc.beta + i, beta1);
        } else {  // paper mode, eqs. 2–6: restart from A, B at every frame
            precise float beta0 = pc.xi * pc.B + 1.0;
            precise float beta1 = pc.xi * beta0 + 1.0;
            precise float alpha0 = pc.A + ld(pc.n_previous + i);
            precise float alpha1 = alpha0 + n;
            st(pc.out_plane + i, kl_bits(alpha1, beta1, alpha0, beta0));
            st(pc.n_previous + i, n);
        }
    }
}
