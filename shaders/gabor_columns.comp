#version 450
// gabor, stage 2: along the columns of the row-filtered planes (gabor_rows.comp), for four θ at
// once: even + i·odd = Σ_j v_j · (a + i·b)(y + j) − DC, v_j = g(j)·exp(i·k·sin θ·j)/Σg, then the
// energy sqrt(even² + odd²) per θ, in src/cpu/gabor.cpp's column_filter order of operations.
// (Where the sine taps of an axis are zero, the CPU leaves their terms out: adding exact zeros
// changes no result.)
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "gabor.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), size = ivec2(pc.size);
    if (p.x >= size.x || p.y >= size.y) return;
    const uint group = gl_GlobalInvocationID.z, n = pc.size.x * pc.size.y;
    const uint a = rows_a(pc.src, group, n), b = rows_b(pc.src, group, pc.groups, n), d = rows_d(pc.src, pc.groups, n);
    const uint i = uint(p.y * size.x + p.x);
    const vec4 c0 = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_cos);
    precise vec4 re = c0 * ld4(a + 4u * i), im = c0 * ld4(b + 4u * i);
    precise vec4 dc = gabor_tap(pc.taps, group, pc.radius, 0, tap_col_dc) * ld(d + i);
    for (int j = 1; j <= pc.radius; ++j) {
        const uint below = uint(reflect101(p.y + j, size.y) * size.x + p.x);
        const uint above = uint(reflect101(p.y - j, size.y) * size.x + p.x);
        const vec4 a_plus = ld4(a + 4u * below), a_minus = ld4(a + 4u * above);
        const vec4 b_plus = ld4(b + 4u * below), b_minus = ld4(b + 4u * above);
        const vec4 c = gabor_tap(pc.taps, group, pc.radius, j, tap_col_cos);
        const vec4 s = gabor_tap(pc.taps, group, pc.radius, j, tap_col_sin);
        re = re + c * (a_plus + a_minus) - s * (b_plus - b_minus);
        im = im + c * (b_plus + b_minus) + s * (a_plus - a_minus);
        dc = dc + gabor_tap(pc.taps, group, pc.radius, j, tap_col_dc) * (ld(d + below) + ld(d + above));
    }
    precise vec4 even = re - dc;
    precise vec4 energy = sqrt(even * even + im * im);
    st4(pc.dst + 4u * (group * n + i), energy);
}
