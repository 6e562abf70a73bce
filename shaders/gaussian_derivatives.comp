// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// gaussian_derivatives: per level, I^(k) = (G_x^(k) * F)² + (G_y^(k) * F)² for k = 0, 1, 2 and
// M = (G_x^(1) * ΔF)² + (G_y^(1) * ΔF)² (src/cpu/gaussian_derivatives.cpp). Separable: the taps
// along the row first, then along the column, reflect-101 within the level, as cv::sepFilter2D.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint F, difference;  // fovea stacks
    uint out_maps; // I0, I1, I2, M stacks, one after the other
    uint taps;     // orders 0, 1, 2: 2·radius + 1 taps each
    int radius;
    uint size;     // cells a level side
    uint levels;
} pc;

// G^(order along x, order along y) * src at p of the level that starts at row `top`.
float response(uint src, int top, ivec2 p, int order_x, int order_y) {
    const int n = int(pc.size), side = 2 * pc.radius + 1;
    precise float column = 0.0;
    for (int v = 0; v < side; ++v) {
        const int y = top + reflect101(p.y + v - pc.radius, n);
        precise float row = 0.0;
        for (int u = 0; u < side; ++u)
            row = row + ld(pc.taps + uint(order_x * side + u)) * ld(src + uint(y * n + reflect101(p.x + u - pc.radius, n)));
        column = column + ld(pc.taps + uint(order_y * side + v)) * row;
    }
    return column;
}

float magnitude(uint src, int top, ivec2 p, int order) {
    precise float gx = response(src, top, p, order, 0);
    precise float gy = response(src, top, p, 0, order);
    precise float m = gx * gx + gy * gy;
    return m;
}

void main() {
    const ivec2 g = ivec2(gl_GlobalInvocationID.xy);
    const int n = int(pc.size);
    if (g.x >= n || g.y >= n * int(pc.levels)) return;
    const int top = g.y / n * n;
    const ivec2 p = ivec2(g.x, g.y - top);
    const uint cell = uint(g.y * n + g.x), stack = pc.levels * pc.size * pc.size;
    for (int k = 0; k < 3; ++k) st(pc.out_maps + uint(k) * stack + cell, magnitude(pc.F, top, p, k));
    st(pc.out_maps + 3u * stack + cell, magnitude(pc.difference, top, p, 1));
}
