// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// gabor, stage 2: along the columns of the row-filtered planes (gabor_rows.comp), for four θ at
// once: even + i·odd = Σ_j v_j · (a + i·b)(y + j) − DC, v_j = g(j)·exp(i·k·sin θ·j)/Σg, then the
// energy sqrt(even² + odd²) per θ, in src/cpu/gabor.cpp's column_filter order of operations.
// (Where the sine taps of an axis are zero, the CPU leaves their terms out: adding exact zeros
// changes no result.)
// Four outputs down the column per invocation (shaders/gabor.glsl: run).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gabor.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

// The row-filtered planes of the invocation's θ group.
struct Planes {
    uint a, b, d;
};

struct Sums {
    vec4 re, im, dc;
};

Sums start(Planes planes, uint i, vec4 cos0, vec4 dc0) {
    precise vec4 re = cos0 * ld4(planes.a + 4u * i), im = cos0 * ld4(planes.b + 4u * i), dc = dc0 * ld(planes.d + i);
    return Sums(re, im, dc);
}

void add(inout Sums t, Planes planes, int x, int y, int j, ivec2 size, vec4 c, vec4 s, vec4 e) {
    const uint below = uint(reflect101(y + j, size.y) * size.x + x), above = uint(reflect101(y - j, size.y) * size.x + x);
    const vec4 a_plus = ld4(planes.a + 4u * below), a_minus = ld4(planes.a + 4u * above);
    const vec4 b_plus = ld4(planes.b + 4u * below), b_minus = ld4(planes.b + 4u * above);
    precise vec4 re = t.re + c * (a_plus + a_minus) - s * (b_plus - b_minus);
    precise vec4 im = t.im + c * (b_plus + b_minus) + s * (a_plus - a_minus);
    precise vec4 dc = t.dc + e * (ld(planes.d + below) + ld(planes.d + above));
    t = Sums(re, im, dc);
}

void store(Sums t, uint dst, uint i, uint group, uint n) {
    precise vec4 even = t.re - t.dc;
    precise vec4 energy = sqrt(even * even + t.im * t.im);
    st4(dst + 4u * (group * n + i), energy);
}

void main() {
    const Tile tile = locate_tile(uvec2(gl_WorkGroupSize.x, run * gl_WorkGroupSize.y));
    const uint src = pc.src[tile.level], dst = pc.dst[tile.level];
    const ivec2 size = ivec2(pc.width[tile.level], pc.height[tile.level]);
    const ivec2 p0 = tile.origin + ivec2(int(gl_LocalInvocationID.x), run * int(gl_LocalInvocationID.y));
    if (p0.x >= size.x || p0.y >= size.y) return;
    const uint group = gl_GlobalInvocationID.z, n = uint(size.x * size.y);
    const Planes planes = Planes(rows_a(src, group, n), rows_b(src, group, pc.groups, n), rows_d(src, pc.groups, n));
    // Past the column's end, the last pixel stands in: its outputs are not stored.
    const int x = p0.x, y0 = p0.y, y1 = min(p0.y + 1, size.y - 1), y2 = min(p0.y + 2, size.y - 1), y3 = min(p0.y + 3, size.y - 1);
    const vec4 cos0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_cos);
    const vec4 dc0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_dc);
    Sums t0 = start(planes, uint(y0 * size.x + x), cos0, dc0), t1 = start(planes, uint(y1 * size.x + x), cos0, dc0),
         t2 = start(planes, uint(y2 * size.x + x), cos0, dc0), t3 = start(planes, uint(y3 * size.x + x), cos0, dc0);
    for (int j = 1; j <= pc.radius; ++j) {
        const vec4 c = gabor_tap(pc.taps, group, pc.radius, j, tap_col_cos);
        const vec4 s = gabor_tap(pc.taps, group, pc.radius, j, tap_col_sin);
        const vec4 e = gabor_tap(pc.taps, group, pc.radius, j, tap_col_dc);
        add(t0, planes, x, y0, j, size, c, s, e);
        add(t1, planes, x, y1, j, size, c, s, e);
        add(t2, planes, x, y2, j, size, c, s, e);
        add(t3, planes, x, y3, j, size, c, s, e);
    }
    store(t0, dst, uint(y0 * size.x + x), group, n);
    if (p0.y + 1 < size.y) store(t1, dst, uint(y1 * size.x + x), group, n);
    if (p0.y + 2 < size.y) store(t2, dst, uint(y2 * size.x + x), group, n);
    if (p0.y + 3 < size.y) store(t3, dst, uint(y3 * size.x + x), group, n);
}
