// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// across_scale_sum, stage 2: Ō = Σ_θ N(⊕ N(O_θ)), one workgroup (the map level is small).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

reduction_group_layout;
layout(push_constant) uniform Params {
    uint orientation_sums;  // one plane per θ, normalised in place
    uint orientations;
    uint out_plane;
    uvec2 size;
    NormalizeParams normalize;
    uint scratch;  // iterative: two planes of the map level
} pc;

void main() {
    const uint n = pc.size.x * pc.size.y;
    for (uint theta = 0u; theta < pc.orientations; ++theta) {
        const uint plane = pc.orientation_sums + theta * n;
        if (pc.normalize.iterative != 0u) normalize_iterative_map(plane, pc.size.x, pc.size.y, pc.normalize, pc.scratch);
        else normalize_map(plane, plane, pc.size.x, pc.size.y, pc.normalize);
    }
    for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size) {
        precise float sum = 0.0;
        for (uint theta = 0u; theta < pc.orientations; ++theta) sum += ld_coherent(pc.orientation_sums + theta * n + i);
        st(pc.out_plane + i, sum);
    }
}
