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

float intensity(uint src, uint row, int x, int width) { return ld(src + 4u * (row + uint(reflect101(x, width)))); }

Sums start(float centre, vec4 cos0, float envelope0) {
    precise vec4 re = cos0 * centre;
    precise float dc = envelope0 * centre;
    return Sums(re, vec4(0.0), dc);
}

void add(inout Sums t, float right, float left, vec4 c, vec4 s, float e) {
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
    // Past the row's end, the outputs are made from reflected pixels and not stored.
    const int x = p0.x, w = size.x;
    const vec4 cos0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_row_cos);
    const float envelope0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_envelope).x;
    const float i0 = intensity(src, row, x, w), i1 = intensity(src, row, x + 1, w), i2 = intensity(src, row, x + 2, w),
                i3 = intensity(src, row, x + 3, w);
    Sums t0 = start(i0, cos0, envelope0), t1 = start(i1, cos0, envelope0), t2 = start(i2, cos0, envelope0),
         t3 = start(i3, cos0, envelope0);
    // At tap j output k reads x + k − j (left_k) and x + k + j (right_k): from one j to the next,
    // three of each four are the last tap's, so that a pixel is fetched once, not 2·run times.
    float left0 = intensity(src, row, x - 1, w), left1 = i0, left2 = i1, left3 = i2;
    float right0 = i1, right1 = i2, right2 = i3, right3 = intensity(src, row, x + 4, w);
    for (int j = 1; j <= pc.radius; ++j) {
        if (j > 1) {
            left3 = left2;
            left2 = left1;
            left1 = left0;
            left0 = intensity(src, row, x - j, w);
            right0 = right1;
            right1 = right2;
            right2 = right3;
            right3 = intensity(src, row, x + 3 + j, w);
        }
        const vec4 c = gabor_tap(pc.taps, group, pc.radius, j, tap_row_cos);
        const vec4 s = gabor_tap(pc.taps, group, pc.radius, j, tap_row_sin);
        const float e = gabor_tap(pc.taps, group, pc.radius, j, tap_envelope).x;
        add(t0, right0, left0, c, s, e);
        add(t1, right1, left1, c, s, e);
        add(t2, right2, left2, c, s, e);
        add(t3, right3, left3, c, s, e);
    }
    store(t0, dst, row + uint(x), group, n);
    if (x + 1 < w) store(t1, dst, row + uint(x + 1), group, n);
    if (x + 2 < w) store(t2, dst, row + uint(x + 2), group, n);
    if (x + 3 < w) store(t3, dst, row + uint(x + 3), group, n);
}
