// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The Gabor taps of src/cpu/gabor.cpp's separable form, as the host writes them (FrameLayout::
// gabor_taps): per group of four θ (one per vec4 lane), per offset j = 0 … radius, six vec4s.
// exp(i·k·(x cos θ + y sin θ)) = exp(i·k·cos θ·x) · exp(i·k·sin θ·y): a complex filter along the
// rows, then one along the columns, less the DC term (the Gaussian alone, scaled per θ).
// Both stages make every level from first_gabor_level in one dispatch (up to
// gabor_levels_per_dispatch; GaborParams in src/vulkan/push_constants.hpp mirrors this block):
// the small levels' dispatches cost lavapipe more than their work.
const uint gabor_levels_per_dispatch = SACCADE_GABOR_LEVELS_PER_DISPATCH;
layout(push_constant) uniform Params {
    uint taps;
    int radius;
    uint groups;  // of four θ: z
    uint levels;  // in this dispatch
    // Per level: rows: src = the level's vec4 plane (I, RG, BY, 0), of which I is read, and dst =
    // the row-filtered planes (below); columns: src = those planes, dst = the energies, a vec4
    // plane per group of four θ.
    uint src[gabor_levels_per_dispatch];
    uint dst[gabor_levels_per_dispatch];
    uint width[gabor_levels_per_dispatch];
    uint height[gabor_levels_per_dispatch];
} pc;

// The level and the first pixel of this workgroup's tile: the host numbers the workgroups level
// by level, each level's tiles of `span` pixels row by row, and dispatches exactly that many.
struct Tile {
    uint level;
    ivec2 origin;
};

Tile locate_tile(uvec2 span) {
    uint first = 0u;
    for (uint k = 0u; k < pc.levels; ++k) {
        const uvec2 tiles = (uvec2(pc.width[k], pc.height[k]) + span - 1u) / span;
        const uint t = gl_WorkGroupID.x - first;
        if (t < tiles.x * tiles.y) return Tile(k, ivec2(uvec2(t % tiles.x, t / tiles.x) * span));
        first += tiles.x * tiles.y;
    }
    return Tile(0u, ivec2(pc.width[0], pc.height[0]));  // not reached: outside level 0, so nothing is written
}

const uint taps_per_offset = SACCADE_GABOR_TAP_WORDS;  // words

// The outputs that one invocation makes along the filter's axis, so that they share the taps, which lavapipe fetches per
// invocation. Their sums are four named variables, t0 … t3, not an array: with arrays indexed
// in a loop inside the loop over the taps, lavapipe made the pass twice as slow, not faster.
const int run = SACCADE_GABOR_RUN;
const uint tap_row_cos = 0u, tap_row_sin = 4u, tap_col_cos = 8u, tap_col_sin = 12u, tap_col_dc = 16u,
           tap_envelope = 20u;  // the envelope in .x: the same for every θ

vec4 gabor_tap(uint taps, uint group, int radius, int j, uint which) {
    return ld4(taps + (group * uint(radius + 1) + uint(j)) * taps_per_offset + which);
}

// The row-filtered planes of a level, per group of four θ: the real part a and the imaginary
// part b of the row filter (vec4 planes), then the Gaussian-filtered d (one plane for all θ).
uint rows_a(uint rows, uint group, uint n) { return rows + 4u * group * n; }
uint rows_b(uint rows, uint group, uint groups, uint n) { return rows + 4u * (groups + group) * n; }
uint rows_d(uint rows, uint groups, uint n) { return rows + 8u * groups * n; }
