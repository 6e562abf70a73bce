// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// saliency: S = G ∗ (Σ w_f N(F̄_f) / Σ w_f), G the Gaussian of saliency.blur, separable with
// reflect-101 (rows first, the taps from −reach to reach, as src/cpu/saliency.cpp), one workgroup
// (the map level is small). A zero weight skips its map, as the CPU does.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

reduction_group_layout;
layout(push_constant) uniform Params {
    uint conspicuity;  // Ī, C̄, Ō planes
    uint scratch;      // N(·) of each, then the blur's rows
    uint out_plane;
    uvec2 size;
    NormalizeParams normalize;
    vec3 weights;  // w_f / Σ w_f
    uint blur_taps;
    int blur_reach;  // −1: no blur
    uint iterative_scratch;  // iterative: two planes of the map level
} pc;

float blurred(uint first, uint stride, int at, int n) {
    precise float sum = 0.0;
    for (int j = -pc.blur_reach; j <= pc.blur_reach; ++j)
        sum += ld(pc.blur_taps + uint(abs(j))) * ld_coherent(first + uint(reflect101(at + j, n)) * stride);
    return sum;
}

void main() {
    const uint n = pc.size.x * pc.size.y;
    for (uint f = 0u; f < 3u; ++f) {
        if (pc.weights[f] == 0.0) continue;
        const uint src = pc.conspicuity + f * n, dst = pc.scratch + f * n;
        if (pc.normalize.iterative != 0u) {
            for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size) st(dst + i, ld(src + i));
            sync_arena();
            normalize_iterative_map(dst, pc.size.x, pc.size.y, pc.normalize, pc.iterative_scratch);
        } else {
            normalize_map(src, dst, pc.size.x, pc.size.y, pc.normalize);
        }
    }
    for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size) {
        precise float s = 0.0;
        for (uint f = 0u; f < 3u; ++f)
            if (pc.weights[f] != 0.0) s = ld_coherent(pc.scratch + f * n + i) * pc.weights[f] + s;
        st(pc.out_plane + i, s);
    }
    if (pc.blur_reach < 0) return;
    sync_arena();
    const int w = int(pc.size.x), h = int(pc.size.y);
    for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size)
        st(pc.scratch + i, blurred(pc.out_plane + uint(int(i) / w * w), 1u, int(i) % w, w));
    sync_arena();
    for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size)
        st(pc.out_plane + i, blurred(pc.scratch + uint(int(i) % w), pc.size.x, int(i) / w, h));
}
