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

// A run of four pixels along the row per invocation: they share the surround's texels (common.glsl:
// interpolate4), and a feature map's values at the four are stored together (st_run).
const int run = SACCADE_CENTER_SURROUND_RUN;

void store(uint channel, uint i, int pixels, vec4 v) { st_run(pc.first_map + channel * pc.feature_stride + i, pixels, v); }

void main() {
    const ivec2 p = ivec2(run * int(gl_GlobalInvocationID.x), int(gl_GlobalInvocationID.y)), map = ivec2(pc.map_size),
                cs = ivec2(pc.center_size), ss = ivec2(pc.surround_size);
    if (p.x >= map.x || p.y >= map.y) return;
    const int pixels = min(run, map.x - p.x);
    const uint z = gl_GlobalInvocationID.z, i = uint(p.y * map.x + p.x), at = uint(p.y * cs.x + p.x);
    const bool colour = z == 0u;
    const uint group = z - 1u;
    const uint center = colour ? pc.center_colour : pc.center_orientation + 4u * group * uint(cs.x * cs.y);
    const uint surround = colour ? pc.surround_colour : pc.surround_orientation + 4u * group * uint(ss.x * ss.y);
    // Past the row's end, the last pixel stands in: its values are not stored. Named, not an
    // array: lavapipe keeps an array indexed in a loop in memory.
    const int x1 = min(1, pixels - 1), x2 = min(2, pixels - 1), x3 = min(3, pixels - 1);
    Texels t = no_texels();
    const vec4 d0 = ld4(center + 4u * at) - interpolate4(t, surround, ss, pc.scale, p);
    const vec4 d1 = ld4(center + 4u * (at + uint(x1))) - interpolate4(t, surround, ss, pc.scale, p + ivec2(x1, 0));
    const vec4 d2 = ld4(center + 4u * (at + uint(x2))) - interpolate4(t, surround, ss, pc.scale, p + ivec2(x2, 0));
    const vec4 d3 = ld4(center + 4u * (at + uint(x3))) - interpolate4(t, surround, ss, pc.scale, p + ivec2(x3, 0));
    if (colour) {
        const vec4 RG = vec4(d0.y, d1.y, d2.y, d3.y), BY = vec4(d0.z, d1.z, d2.z, d3.z);
        store(0u, i, pixels, abs(vec4(d0.x, d1.x, d2.x, d3.x)));
        store(1u, i, pixels, max(RG, 0.0));
        store(2u, i, pixels, max(-RG, 0.0));
        store(3u, i, pixels, max(BY, 0.0));
        store(4u, i, pixels, max(-BY, 0.0));
        return;
    }
    const uint channels = min(4u, pc.orientations - 4u * group);
    // A constant count, so that the lanes are unrolled: lavapipe indexes a vec4 by a variable
    // through memory, which took a fifth of this pass.
    for (int lane = 0; lane < 4; ++lane) {
        if (uint(lane) >= channels) break;
        store(5u + 4u * group + uint(lane), i, pixels, max(vec4(d0[lane], d1[lane], d2[lane], d3[lane]), 0.0));
    }
}
