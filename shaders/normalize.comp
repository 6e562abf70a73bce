// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// normalize: N(·) of every feature map in one dispatch, one workgroup per map (the map's row of
// the feature table), the reductions in shared memory. maxima: N(·) of the map at its centre
// level goes into the map's entry, not into a plane: across_scale_sum applies it as it reads the
// map at the map level (an affine map of the values, which commutes with the reduction's
// low-pass), which saves writing and reading every normalised pixel. iterative: the map at the
// map level (its chain's last plane) normalised in place, and the identity in its entry.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

reduction_group_layout;
layout(push_constant) uniform Params {
    uint feature_table;
    NormalizeParams normalize;
    int map_level;
    uvec2 frame;       // the input's size, which gives every level's map size
    uint scratch;      // iterative: two planes of the map level per feature map
} pc;

void main() {
    const uint k = gl_WorkGroupID.x, entry = pc.feature_table + k * entry_words;
    Normalisation N;
    if (pc.normalize.iterative != 0u) {
        const int center = int(ldu(entry + entry_level));
        const uint at_map = chain_plane(ldu(entry + entry_chain), center, pc.map_level, pc.map_level, pc.frame);
        const uvec2 size = map_size_at(pc.frame, pc.map_level);
        const uint plane = (size.x * size.y + 3u) / 4u * 4u;
        normalize_iterative_map(at_map, size.x, size.y, pc.normalize, pc.scratch + 2u * k * plane);
        N = Normalisation(0.0, 1.0, 1.0);
    } else {
        N = normalisation(ldu(entry + entry_raw), ldu(entry + entry_width), ldu(entry + entry_height), pc.normalize);
    }
    if (gl_LocalInvocationIndex != 0u) return;
    st(entry + entry_lo, N.lo);
    st(entry + entry_scale, N.scale);
    st(entry + entry_factor, N.factor);
}
