#version 450
// center_surround: |F(c) ⊖ F(s)| for one (c, s) pair, all its feature maps in one dispatch, four
// channels at a time from the vec4 planes: z = 0 is (I, RG, BY), z ≥ 1 the group z − 1 of four θ.
// Feature map k = channel · pairs + pair (channel 0, 1, 2: I, RG, BY; 3 + θ: the orientations),
// as the CPU engine orders them.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint center_colour, surround_colour;            // vec4 planes (I, RG, BY, 0)
    uint center_orientation, surround_orientation;  // vec4 planes, one per group of four θ
    uvec2 center_size, surround_size;
    float scale;  // surround pixels per center pixel: 2^−(s − c)
    uint first_map;       // the pair's intensity map; its map of channel c is at first_map + c · feature_stride
    uint feature_stride;  // FrameLayout::feature_stride
    uint orientations;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), cs = ivec2(pc.center_size), ss = ivec2(pc.surround_size);
    if (p.x >= cs.x || p.y >= cs.y) return;
    const uint z = gl_GlobalInvocationID.z, i = uint(p.y * cs.x + p.x);
    const bool colour = z == 0u;
    const uint group = z - 1u;
    const uint center = colour ? pc.center_colour : pc.center_orientation + 4u * group * uint(cs.x * cs.y);
    const uint surround = colour ? pc.surround_colour : pc.surround_orientation + 4u * group * uint(ss.x * ss.y);
    const uint first_channel = colour ? 0u : 3u + 4u * group;
    const uint channels = colour ? 3u : min(4u, pc.orientations - 4u * group);
    const vec4 difference = abs(ld4(center + 4u * i) - interpolate4(surround, ss, pc.scale, p));
    // A constant count, so that the lanes are unrolled: lavapipe indexes a vec4 by a variable
    // through memory, which took a fifth of this pass.
    for (int lane = 0; lane < 4; ++lane) {
        if (uint(lane) >= channels) break;
        st(pc.first_map + (first_channel + uint(lane)) * pc.feature_stride + i, difference[lane]);
    }
}
