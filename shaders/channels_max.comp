// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// channels, stage 1: max(r + g + b) over the frame, for the hue threshold relative to max(I).
// A grid-stride loop over quads of pixels per invocation, a tree in shared memory per workgroup,
// one atomicMax each.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "frame.glsl"

const uint group_size = 64u;  // channels_max_group in src/vulkan/vulkan_engine.cpp
layout(local_size_x = group_size) in;
layout(push_constant) uniform Params {
    uint frame;   // word offset of the frame (shaders/frame.glsl)
    uint pixels;
} pc;

shared uint partial[group_size];

void main() {
    uint best = 0u;
    const uint stride = gl_NumWorkGroups.x * group_size;
    for (uint q = gl_GlobalInvocationID.x; 4u * q < pc.pixels; q += stride) {
        uvec3 bgr[4];
        frame_quad(pc.frame, q, bgr);
        // A constant count, so that bgr[k] is unrolled: lavapipe keeps an array indexed by a
        // variable in memory, which made this pass twice as slow.
        for (uint k = 0u; k < 4u; ++k) best = max(best, 4u * q + k < pc.pixels ? bgr[k].x + bgr[k].y + bgr[k].z : 0u);
    }
    const uint l = gl_LocalInvocationIndex;
    partial[l] = best;
    barrier();
    for (uint s = group_size / 2u; s > 0u; s >>= 1u) {
        if (l < s) partial[l] = max(partial[l], partial[l + s]);
        barrier();
    }
    if (l == 0u) atomicMax(words[max_sum_word], partial[0]);
}
