// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// disparity: Gonçalves' D_a, a cascade correlation of I^(2) of the left (the frame) and the right
// image (src/cpu/disparity.cpp, which documents the rules). Level by level, coarse to fine, since
// every level starts from the coarser one's shifts: one workgroup, a barrier between levels.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "fovea_cells.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform Params {
    uint I2, I2_right;  // fovea stacks
    uint windows;       // per level x, y, w, h as floats
    uint shift;         // d per cell, as floats: what the next level starts from
    uint out_plane;     // D
    uint size, levels;
    int range, radius;  // goncalves.disparity_range, disparity_patch
    uint stereo;        // 0 without a right image: D = 0
} pc;

int window(uint k, uint field) { return int(ld(pc.windows + 4u * k + field)); }

// The shift of cell (i, j) of level k: the candidates lo … hi around the predicted one, as
// candidates() of src/cpu/disparity.cpp, then the least sum of squared differences.
int shift_of(uint k, int i, int j) {
    const int n = int(pc.size), r = pc.radius, W = window(k, 2u), top = int(k) * n;
    const int cap = pc.range * window(0u, 2u) / W;
    int predicted = 0, lo = 0, hi = pc.range;
    if (k > 0u) {
        const uint c = k - 1u;
        const int coarser = window(c, 2u);
        const int pi = cell_index(cell_middle(window(k, 0u), W, n, i), window(c, 0u), coarser, n);
        const int pj = cell_index(cell_middle(window(k, 1u), window(k, 3u), n, j), window(c, 1u), window(c, 3u), n);
        const int q = int(ld_coherent(pc.shift + uint((int(c) * n + pj) * n + pi)));
        predicted = min((2 * q * coarser + W) / (2 * W), cap);
        const int rho = (coarser + W - 1) / W;
        lo = max(0, predicted - rho);
        hi = min(cap, predicted + rho);
    }
    const int x0 = max(0, i - r), x1 = min(n - 1, i + r), y0 = max(0, j - r), y1 = min(n - 1, j + r);
    if (predicted > x0) return predicted;  // the match is beyond the window
    int d = predicted;
    float best = 0.0;
    for (int s = lo; s <= min(hi, x0); ++s) {  // the candidates whose shifted patch lies inside the level
        precise float cost = 0.0;
        for (int y = top + y0; y <= top + y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                precise float e = ld(pc.I2 + uint(y * n + x)) - ld(pc.I2_right + uint(y * n + x - s));
                cost = cost + e * e;
            }
        if (s == lo || cost < best || (cost == best && abs(s - predicted) < abs(d - predicted))) {
            best = cost;
            d = s;
        }
    }
    return d;
}

void main() {
    const int n = int(pc.size), per_level = n * n;
    for (uint k = 0u; k < pc.levels; ++k) {
        const int W = window(k, 2u), whole = pc.range * window(0u, 2u);
        for (int cell = int(gl_LocalInvocationIndex); cell < per_level; cell += 256) {
            const int d = pc.stereo != 0u ? shift_of(k, cell % n, cell / n) : 0;
            const uint at = k * uint(per_level) + uint(cell);
            st(pc.shift + at, float(d));
            precise float D = float(d * W) / float(whole);
            st(pc.out_plane + at, D);
        }
        memoryBarrierBuffer();
        barrier();
    }
}
