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
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 ss = ivec2(pc.src_size), ds = ivec2(pc.dst_size);
    if (p.x >= ds.x || p.y >= ds.y) return;
    uint cols[5];
    uint row_starts[5];  // in pixels
    for (int k = 0; k < 5; ++k) {
        cols[k] = uint(reflect101(2 * p.x + k - 2, ss.x));
        row_starts[k] = uint(reflect101(2 * p.y + k - 2, ss.y) * ss.x);
    }
    vec4 rows[5];
    for (int k = 0; k < 5; ++k) {
        const uint row = pc.src + 4u * row_starts[k];
        precise vec4 r = ld4(row + 4u * cols[2]) * 6.0 + (ld4(row + 4u * cols[1]) + ld4(row + 4u * cols[3])) * 4.0 +
                         ld4(row + 4u * cols[0]) + ld4(row + 4u * cols[4]);
        rows[k] = r;
    }
    precise vec4 v = (rows[2] * 6.0 + (rows[1] + rows[3]) * 4.0 + rows[0] + rows[4]) * (1.0 / 256.0);
    st4(pc.dst + 4u * uint(p.y * ds.x + p.x), v);
}
