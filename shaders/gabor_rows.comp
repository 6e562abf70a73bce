#version 450
// gabor, stage 1: along the rows of one intensity level, for four θ at once (z = group of θ):
// a + i·b = Σ_j u_j · I(x + j), u_j = g(j)·exp(i·k·cos θ·j), and d = Σ_j g(j) · I(x + j), with
// reflect-101 borders, in src/cpu/gabor.cpp's row_filter order of operations.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gabor.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), size = ivec2(pc.size);
    if (p.x >= size.x || p.y >= size.y) return;
    const uint group = gl_GlobalInvocationID.z, n = pc.size.x * pc.size.y, row = uint(p.y * size.x);
    const float centre = ld(pc.src + 4u * (row + uint(p.x)));
    precise vec4 re = gabor_tap(pc.taps, group, pc.radius, 0, tap_row_cos) * centre, im = vec4(0.0);
    precise float dc = gabor_tap(pc.taps, group, pc.radius, 0, tap_envelope).x * centre;
    for (int j = 1; j <= pc.radius; ++j) {
        const float right = ld(pc.src + 4u * (row + uint(reflect101(p.x + j, size.x))));
        const float left = ld(pc.src + 4u * (row + uint(reflect101(p.x - j, size.x))));
        precise float sum = right + left;
        precise float difference = right - left;
        re = re + gabor_tap(pc.taps, group, pc.radius, j, tap_row_cos) * sum;
        im = im + gabor_tap(pc.taps, group, pc.radius, j, tap_row_sin) * difference;
        dc = dc + gabor_tap(pc.taps, group, pc.radius, j, tap_envelope).x * sum;
    }
    const uint i = row + uint(p.x);
    st4(rows_a(pc.dst, group, n) + 4u * i, re);
    st4(rows_b(pc.dst, group, pc.groups, n) + 4u * i, im);
    if (group == 0u) st(rows_d(pc.dst, pc.groups, n) + i, dc);
}
