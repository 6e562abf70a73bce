#version 450
// pyr_down: one level of the (I, RG, BY) pyramid from the one above, [1 4 6 4 1]/16 separable,
// reflect-101, 2× decimation, in cv::pyrDown's order of operations (rows first, then the column);
// the three channels at once, as vec4s.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint src;  // vec4s (I, RG, BY, 0) of src_size
    uint dst;  // vec4s of dst_size
    uvec2 src_size;
    uvec2 dst_size;
} pc;

void main() {
    // A 2 × 2 block of outputs: their 5 × 5 footprints overlap in 7 × 7 source pixels.
    const ivec2 p0 = 2 * ivec2(gl_GlobalInvocationID.xy);
    const ivec2 ss = ivec2(pc.src_size), ds = ivec2(pc.dst_size);
    if (p0.x >= ds.x || p0.y >= ds.y) return;
    uint cols[7];
    uint row_starts[7];  // in pixels
    for (int k = 0; k < 7; ++k) {
        cols[k] = uint(reflect101(2 * p0.x + k - 2, ss.x));
        row_starts[k] = uint(reflect101(2 * p0.y + k - 2, ss.y) * ss.x);
    }
    vec4 rows[2][7];  // per output column, the seven source rows filtered along x
    for (int k = 0; k < 7; ++k) {
        const uint row = pc.src + 4u * row_starts[k];
        vec4 v[7];
        for (int j = 0; j < 7; ++j) v[j] = ld4(row + 4u * cols[j]);
        for (int o = 0; o < 2; ++o) {
            precise vec4 r = v[2 * o + 2] * 6.0 + (v[2 * o + 1] + v[2 * o + 3]) * 4.0 + v[2 * o] + v[2 * o + 4];
            rows[o][k] = r;
        }
    }
    for (int oy = 0; oy < 2; ++oy)
        for (int ox = 0; ox < 2; ++ox) {
            const ivec2 p = p0 + ivec2(ox, oy);
            if (p.x >= ds.x || p.y >= ds.y) continue;
            const int k = 2 * oy;
            precise vec4 v = (rows[ox][k + 2] * 6.0 + (rows[ox][k + 1] + rows[ox][k + 3]) * 4.0 + rows[ox][k] + rows[ox][k + 4]) *
                             (1.0 / 256.0);
            st4(pc.dst + 4u * uint(p.y * ds.x + p.x), v);
        }
}
