// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// channels, stage 2: BGR8 → (I, RG, BY) of pyramid level 0 as vec4s (src/cpu/channels.cpp), where a
// centre is at level 0; otherwise channels_pyr_down makes level 1 straight from the frame.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "frame.glsl"
#include "channels.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform Params {
    uint frame;      // word offset of the frame (shaders/frame.glsl)
    uint out_plane;  // vec4s (I, RG, BY, 0), one per pixel
    uint pixels;
    float intensity_threshold;
} pc;

void main() {
    const uint q = gl_GlobalInvocationID.x;  // pixels 4q … 4q + 3
    if (4u * q >= pc.pixels) return;
    const float threshold = intensity_cut(pc.intensity_threshold);
    uvec3 quad[4];
    frame_quad(pc.frame, q, quad);
    for (uint k = 0u; k < 4u; ++k)  // a constant count: lavapipe keeps quad[k] in memory otherwise
        if (4u * q + k < pc.pixels) st4(pc.out_plane + 4u * (4u * q + k), opponency(quad[k], threshold));
}
