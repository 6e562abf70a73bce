// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// channels, stage 2, where no centre is at level 0: pyramid level 1 straight from the BGR8 frame,
// pyr_down (shaders/pyr_down.glsl) over the (I, RG, BY) of each source pixel as channels makes
// them. The same floats as channels then pyr_down, without writing and reading back level 0,
// the largest plane.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "frame.glsl"
#include "channels.glsl"
const int block_height = SACCADE_CHANNELS_PYR_DOWN_BLOCK_HEIGHT;
#include "pyr_down.glsl"

layout(local_size_x = 8, local_size_y = 2) in;
layout(push_constant) uniform Params {
    uint frame;  // word offset of the frame (shaders/frame.glsl), of src_size
    uint dst;    // vec4s (I, RG, BY, 0) of level 1, of dst_size
    uvec2 src_size;
    uvec2 dst_size;
    float intensity_threshold;
} pc;

float threshold;

vec4 source(uint pixel) { return opponency(frame_pixel(pc.frame, pixel), threshold); }

void store(ivec2 p, int columns, vec4 v0, vec4 v1, vec4 v2, vec4 v3) {
    store_vec4s(pc.dst, int(pc.dst_size.x), p, columns, v0, v1, v2, v3);
}

void main() {
    const ivec2 p0 = ivec2(block_width, block_height) * ivec2(gl_GlobalInvocationID.xy);
    if (p0.x >= int(pc.dst_size.x) || p0.y >= int(pc.dst_size.y)) return;
    threshold = intensity_cut(pc.intensity_threshold);
    pyr_down_block(p0, ivec2(pc.src_size), ivec2(pc.dst_size));
}
