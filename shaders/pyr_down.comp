#version 450
// pyr_down: one level of the (I, RG, BY) pyramid from the one above, [1 4 6 4 1]/16 separable,
// reflect-101, 2× decimation, in cv::pyrDown's order of operations (rows first, then the column).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint src;  // three planes of src_size
    uint dst;  // three planes of dst_size
    uvec2 src_size;
    uvec2 dst_size;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    const ivec2 ss = ivec2(pc.src_size), ds = ivec2(pc.dst_size);
    if (p.x >= ds.x || p.y >= ds.y) return;
    int cols[5];
    uint row_starts[5];
    for (int k = 0; k < 5; ++k) {
        cols[k] = reflect101(2 * p.x + k - 2, ss.x);
        row_starts[k] = uint(reflect101(2 * p.y + k - 2, ss.y) * ss.x);
    }
    for (uint c = 0u; c < 3u; ++c) {
        const uint plane = pc.src + c * uint(ss.x * ss.y);
        float rows[5];
        for (int k = 0; k < 5; ++k) {
            const uint row = plane + row_starts[k];
            precise float r = ld(row + cols[2]) * 6.0 + (ld(row + cols[1]) + ld(row + cols[3])) * 4.0 + ld(row + cols[0]) +
                              ld(row + cols[4]);
            rows[k] = r;
        }
        precise float v = (rows[2] * 6.0 + (rows[1] + rows[3]) * 4.0 + rows[0] + rows[4]) * (1.0 / 256.0);
        st(pc.dst + c * uint(ds.x * ds.y) + uint(p.y * ds.x + p.x), v);
    }
}
