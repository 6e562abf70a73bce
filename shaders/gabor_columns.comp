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

// The row-filtered planes at one pixel.
struct Texel {
    vec4 a, b;
    float d;
};

Texel texel(Planes planes, int x, int y, ivec2 size) {
    const uint i = uint(reflect101(y, size.y) * size.x + x);
    return Texel(ld4(planes.a + 4u * i), ld4(planes.b + 4u * i), ld(planes.d + i));
}

Sums start(Texel centre, vec4 cos0, vec4 dc0) {
    precise vec4 re = cos0 * centre.a, im = cos0 * centre.b, dc = dc0 * centre.d;
    return Sums(re, im, dc);
}

void add(inout Sums t, Texel below, Texel above, vec4 c, vec4 s, vec4 e) {
    precise vec4 re = t.re + c * (below.a + above.a) - s * (below.b - above.b);
    precise vec4 im = t.im + c * (below.b + above.b) + s * (below.a - above.a);
    precise vec4 dc = t.dc + e * (below.d + above.d);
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
    // Past the column's end, the outputs are made from reflected pixels and not stored.
    const int x = p0.x, y = p0.y;
    const vec4 cos0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_cos);
    const vec4 dc0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_dc);
    const Texel c0 = texel(planes, x, y, size), c1 = texel(planes, x, y + 1, size), c2 = texel(planes, x, y + 2, size),
                c3 = texel(planes, x, y + 3, size);
    Sums t0 = start(c0, cos0, dc0), t1 = start(c1, cos0, dc0), t2 = start(c2, cos0, dc0), t3 = start(c3, cos0, dc0);
    // At tap j output k reads y + k − j (above_k) and y + k + j (below_k): from one j to the next,
    // three of each four are the last tap's, so that a pixel is fetched once, not 2·run times.
    Texel above0 = texel(planes, x, y - 1, size), above1 = c0, above2 = c1, above3 = c2;
    Texel below0 = c1, below1 = c2, below2 = c3, below3 = texel(planes, x, y + 4, size);
    for (int j = 1; j <= pc.radius; ++j) {
        if (j > 1) {
            above3 = above2;
            above2 = above1;
            above1 = above0;
            above0 = texel(planes, x, y - j, size);
            below0 = below1;
            below1 = below2;
            below2 = below3;
            below3 = texel(planes, x, y + 3 + j, size);
        }
        const vec4 c = gabor_tap(pc.taps, group, pc.radius, j, tap_col_cos);
        const vec4 s = gabor_tap(pc.taps, group, pc.radius, j, tap_col_sin);
        const vec4 e = gabor_tap(pc.taps, group, pc.radius, j, tap_col_dc);
        add(t0, below0, above0, c, s, e);
        add(t1, below1, above1, c, s, e);
        add(t2, below2, above2, c, s, e);
        add(t3, below3, above3, c, s, e);
    }
    store(t0, dst, uint(y * size.x + x), group, n);
    if (y + 1 < size.y) store(t1, dst, uint((y + 1) * size.x + x), group, n);
    if (y + 2 < size.y) store(t2, dst, uint((y + 2) * size.x + x), group, n);
    if (y + 3 < size.y) store(t3, dst, uint((y + 3) * size.x + x), group, n);
}
