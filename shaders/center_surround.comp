// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// center_surround: F(c) − F(s)↑ for one (c, s) pair over the centre level's maps (its pixels
// inside the frame), all its feature maps in one dispatch, four channels at a time from the vec4
// planes: z = 0 is (I, RG, BY), whose difference gives |I|, RG+, RG−, BY+, BY−; z ≥ 1 the group
// z − 1 of four θ, each max(difference, 0) (src/feature_maps.hpp). Feature map k = channel ·
// pairs + pair, as the CPU engine orders them.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint center_colour, surround_colour;            // vec4 planes (I, RG, BY, 0)
    uint center_orientation, surround_orientation;  // vec4 planes, one per group of four θ
    uvec2 center_size, surround_size;               // the pyramid's planes
    uvec2 map_size;                                 // the feature maps': the centre level's pixels inside the frame
    float scale;  // surround pixels per center pixel: 2^−(s − c)
    uint first_map;       // the pair's intensity map; its map of channel c is at first_map + c · feature_stride
    uint feature_stride;  // FrameLayout::feature_stride
    uint orientations;
} pc;

void store(uint channel, uint i, float v) { st(pc.first_map + channel * pc.feature_stride + i, v); }

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), cs = ivec2(pc.center_size), ss = ivec2(pc.surround_size);
    if (p.x >= int(pc.map_size.x) || p.y >= int(pc.map_size.y)) return;
    const uint z = gl_GlobalInvocationID.z, i = uint(p.y) * pc.map_size.x + uint(p.x), at = uint(p.y * cs.x + p.x);
    const bool colour = z == 0u;
    const uint group = z - 1u;
    const uint center = colour ? pc.center_colour : pc.center_orientation + 4u * group * uint(cs.x * cs.y);
    const uint surround = colour ? pc.surround_colour : pc.surround_orientation + 4u * group * uint(ss.x * ss.y);
    const vec4 difference = ld4(center + 4u * at) - interpolate4(surround, ss, pc.scale, p);
    if (colour) {
        store(0u, i, abs(difference.x));
        store(1u, i, max(difference.y, 0.0));
        store(2u, i, max(-difference.y, 0.0));
        store(3u, i, max(difference.z, 0.0));
        store(4u, i, max(-difference.z, 0.0));
        return;
    }
    const uint channels = min(4u, pc.orientations - 4u * group);
    // A constant count, so that the lanes are unrolled: lavapipe indexes a vec4 by a variable
    // through memory, which took a fifth of this pass.
    for (int lane = 0; lane < 4; ++lane) {
        if (uint(lane) >= channels) break;
        store(5u + 4u * group + uint(lane), i, max(difference[lane], 0.0));
    }
}
