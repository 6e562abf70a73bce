// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// saliency: Gonçalves' eq. 7, S = Σ w·map (src/cpu/fovea_saliency.cpp): I^(0), I^(1), I^(2) and M
// divided by their maxima over the fovea (a map whose maximum is 0 adds 0), then D, all times the
// cell's low-level weight W, then E, P, T, H as they are, summed in that order. One workgroup:
// the fovea is small.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform Params {
    uint features;  // I0, I1, I2, M stacks
    uint D;         // the disparity pass's stack
    uint maps;      // E, P, T, H, W stacks
    uint out_plane; // S
    uint cells;     // per stack
    uint weights;   // w_I0, w_I1, w_I2, w_M, w_D, w_E, w_P, w_T, w_H: they change per frame
} pc;

shared vec4 partial[256];

void main() {
    const uint t = gl_LocalInvocationIndex;
    vec4 hi = vec4(0.0);
    for (uint i = t; i < pc.cells; i += 256u)
        for (uint f = 0u; f < 4u; ++f) hi[f] = max(hi[f], ld(pc.features + f * pc.cells + i));
    partial[t] = hi;
    barrier();
    for (uint stride = 128u; stride > 0u; stride >>= 1u) {
        if (t < stride) partial[t] = max(partial[t], partial[t + stride]);
        barrier();
    }
    precise vec4 scale = vec4(0.0);
    for (uint f = 0u; f < 4u; ++f)
        if (partial[0][f] > 0.0) scale[f] = ld(pc.weights + f) / partial[0][f];
    for (uint i = t; i < pc.cells; i += 256u) {
        precise float s = 0.0;
        for (uint f = 0u; f < 4u; ++f) s = s + ld(pc.features + f * pc.cells + i) * scale[f];
        s = s + ld(pc.D + i) * ld(pc.weights + 4u);
        s = s * ld(pc.maps + 4u * pc.cells + i);
        for (uint f = 0u; f < 4u; ++f) s = s + ld(pc.maps + f * pc.cells + i) * ld(pc.weights + 5u + f);
        st(pc.out_plane + i, s);
    }
}
