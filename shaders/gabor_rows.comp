// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// gabor, stage 1: along the rows of the intensity levels, for four θ at once (z = group of θ):
// a + i·b = Σ_j u_j · I(x + j), u_j = g(j)·exp(i·k·cos θ·j), and d = Σ_j g(j) · I(x + j), with
// reflect-101 borders, in src/cpu/gabor.cpp's row_filter order of operations.
// Four outputs along the row per invocation (shaders/gabor.glsl: run).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gabor.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

struct Sums {
    vec4 re, im;
    float dc;
};

float intensity(uint src, uint row, int x) { return ld(src + 4u * (row + uint(x))); }

Sums start(uint src, uint row, int x, vec4 cos0, float envelope0) {
    const float centre = intensity(src, row, x);
    precise vec4 re = cos0 * centre;
    precise float dc = envelope0 * centre;
    return Sums(re, vec4(0.0), dc);
}

void add(inout Sums t, uint src, uint row, int x, int j, int width, vec4 c, vec4 s, float e) {
    const float right = intensity(src, row, reflect101(x + j, width)), left = intensity(src, row, reflect101(x - j, width));
    precise float sum = right + left;
    precise float difference = right - left;
    precise vec4 re = t.re + c * sum;
    precise vec4 im = t.im + s * difference;
    precise float dc = t.dc + e * sum;
    t = Sums(re, im, dc);
}

void store(Sums t, uint dst, uint i, uint group, uint n) {
    st4(rows_a(dst, group, n) + 4u * i, t.re);
    st4(rows_b(dst, group, pc.groups, n) + 4u * i, t.im);
    if (group == 0u) st(rows_d(dst, pc.groups, n) + i, t.dc);
}

void main() {
    const Tile tile = locate_tile(uvec2(run * gl_WorkGroupSize.x, gl_WorkGroupSize.y));
    const uint src = pc.src[tile.level], dst = pc.dst[tile.level];
    const ivec2 size = ivec2(pc.width[tile.level], pc.height[tile.level]);
    const ivec2 p0 = tile.origin + ivec2(run * int(gl_LocalInvocationID.x), int(gl_LocalInvocationID.y));
    if (p0.x >= size.x || p0.y >= size.y) return;
    const uint group = gl_GlobalInvocationID.z, n = uint(size.x * size.y), row = uint(p0.y * size.x);
    // Past the row's end, the last pixel stands in: its outputs are not stored.
    const int x0 = p0.x, x1 = min(p0.x + 1, size.x - 1), x2 = min(p0.x + 2, size.x - 1), x3 = min(p0.x + 3, size.x - 1);
    const vec4 cos0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_row_cos);
    const float envelope0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_envelope).x;
    Sums t0 = start(src, row, x0, cos0, envelope0), t1 = start(src, row, x1, cos0, envelope0),
         t2 = start(src, row, x2, cos0, envelope0), t3 = start(src, row, x3, cos0, envelope0);
    for (int j = 1; j <= pc.radius; ++j) {
        const vec4 c = gabor_tap(pc.taps, group, pc.radius, j, tap_row_cos);
        const vec4 s = gabor_tap(pc.taps, group, pc.radius, j, tap_row_sin);
        const float e = gabor_tap(pc.taps, group, pc.radius, j, tap_envelope).x;
        add(t0, src, row, x0, j, size.x, c, s, e);
        add(t1, src, row, x1, j, size.x, c, s, e);
        add(t2, src, row, x2, j, size.x, c, s, e);
        add(t3, src, row, x3, j, size.x, c, s, e);
    }
    store(t0, dst, row + uint(x0), group, n);
    if (p0.x + 1 < size.x) store(t1, dst, row + uint(x1), group, n);
    if (p0.x + 2 < size.x) store(t2, dst, row + uint(x2), group, n);
    if (p0.x + 3 < size.x) store(t3, dst, row + uint(x3), group, n);
}
