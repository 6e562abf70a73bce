// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// across_scale_sum: ⊕ of the normalised feature maps at the map level, z selecting the sum, each
// map's plane at the map level (its chain's last) with the N(·) that the normalize pass left in
// its feature-table entry: z = 0: Ī = ⊕ N(I); z = 1: C̄ = ⊕ [N(RG+) + N(RG−) + N(BY+) + N(BY−)];
// z = 2 + θ: ⊕ N(O_θ), normalised and summed into Ō by across_scale_sum_orientation. Maps are
// added in the CPU engine's order. A run of four pixels along the row per invocation: each map's
// entry is fetched once for the four (lavapipe pays a fetch per invocation, uniform or not).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint feature_table;
    uint pairs;
    int map_level;
    uvec2 size;             // the map level's
    uint conspicuity;       // Ī, C̄, Ō planes
    uint orientation_sums;  // one plane per θ
    uvec2 frame;            // the input's size
} pc;

const uint colour_channels = 5u;  // I, RG+, RG−, BY+, BY− (src/feature_maps.hpp)

const int run = SACCADE_ACROSS_SCALE_SUM_RUN;

void main() {
    const ivec2 p = ivec2(run * int(gl_GlobalInvocationID.x), int(gl_GlobalInvocationID.y));
    if (p.x >= int(pc.size.x) || p.y >= int(pc.size.y)) return;
    const int pixels = min(run, int(pc.size.x) - p.x);
    const uint z = gl_GlobalInvocationID.z, n = pc.size.x * pc.size.y, i = uint(p.y) * pc.size.x + uint(p.x);
    const uint first = z == 0u ? 0u : (z == 1u ? pc.pairs : (colour_channels + z - 2u) * pc.pairs);
    const uint count = z == 1u ? (colour_channels - 1u) * pc.pairs : pc.pairs;
    precise vec4 sum = vec4(0.0);
    for (uint k = first; k < first + count; ++k) {
        // The entry as two vec4s (entries are 8 words, on whole vec4s): fewer fetches.
        const uint entry = pc.feature_table + k * entry_words;
        const uvec4 plane = ldu4(entry + entry_raw);
        const vec4 normalisation = ld4(entry + entry_lo);
        const Normalisation N = Normalisation(normalisation[entry_lo - 4u], normalisation[entry_scale - 4u],
                                              normalisation[entry_factor - 4u]);
        const uint at_map = chain_plane(floatBitsToUint(normalisation[entry_chain - 4u]), int(plane[entry_level]), pc.map_level,
                                        pc.map_level, pc.frame);
        sum += apply(N, ld_run(at_map + i, pixels));
    }
    const uint out_plane = z < 2u ? pc.conspicuity + z * n : pc.orientation_sums + (z - 2u) * n;
    st_run(out_plane + i, pixels, sum);
}
