// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// pyr_down: one level of the pyramid from the one above (shaders/pyr_down.glsl), a block of
// outputs per invocation.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
const int block_height = SACCADE_PYR_DOWN_BLOCK_HEIGHT;
#include "pyr_down.glsl"

layout(local_size_x = 8, local_size_y = 2) in;
layout(push_constant) uniform Params {
    uint src;  // vec4s (I, RG, BY, 0) of src_size
    uint dst;  // vec4s of dst_size
    uvec2 src_size;
    uvec2 dst_size;
} pc;

vec4 source(uint pixel) { return ld4(pc.src + 4u * pixel); }

void store(ivec2 p, int columns, vec4 v0, vec4 v1, vec4 v2, vec4 v3) {
    store_vec4s(pc.dst, int(pc.dst_size.x), p, columns, v0, v1, v2, v3);
}

void main() {
    const ivec2 p0 = ivec2(block_width, block_height) * ivec2(gl_GlobalInvocationID.xy);
    if (p0.x >= int(pc.dst_size.x) || p0.y >= int(pc.dst_size.y)) return;
    pyr_down_block(p0, ivec2(pc.src_size), ivec2(pc.dst_size));
}
