#version 450
// center_surround: |F(c) ⊖ F(s)| for one (c, s) pair, all its feature maps in one dispatch:
// z = 0, 1, 2 are I, RG, BY, z ≥ 3 the orientations. Feature map k = z · pairs + pair, as the
// CPU engine orders them; its offset comes from the feature table.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint center_colour, surround_colour;            // vec4 planes (I, RG, BY, 0)
    uint center_orientation, surround_orientation;  // one plane per θ each
    uvec2 center_size, surround_size;
    float scale;  // surround pixels per center pixel: 2^−(s − c)
    uint feature_table;
    uint pair, pairs;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), cs = ivec2(pc.center_size), ss = ivec2(pc.surround_size);
    if (p.x >= cs.x || p.y >= cs.y) return;
    const uint z = gl_GlobalInvocationID.z;
    // I, RG, BY: channel z of the vec4 planes; orientations: plane z − 3.
    const bool colour = z < 3u;
    const uint stride = colour ? 4u : 1u;
    const uint center = colour ? pc.center_colour + z : pc.center_orientation + (z - 3u) * uint(cs.x * cs.y);
    const uint surround = colour ? pc.surround_colour + z : pc.surround_orientation + (z - 3u) * uint(ss.x * ss.y);
    const uint out_map = ldu(pc.feature_table + (z * pc.pairs + pc.pair) * entry_words + entry_raw);
    const uint i = uint(p.y * cs.x + p.x);
    st(out_map + i, abs(ld(center + stride * i) - interpolate(surround, stride, ss, pc.scale, p)));
}
