// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// center_surround, stage 2: every feature map brought to the map level, into the last plane of
// its chain (src/vulkan/frame_layout.hpp), where ⊕ adds it and the iterative N(·) works on it.
// step ≥ 0: the maps at level `step` (those whose centre is there, and those the step before
// made) one level down: shaders/pyr_down.glsl's block, four maps at a time in the vec4 lanes, z
// the group of four (src/cpu/center_surround.cpp's to_map_level). step < 0: the maps whose centre
// is at or above the map level (the last pairs) copied or interpolated bilinearly to it, a
// workgroup a map (lavapipe pays for every workgroup, and these maps are small).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
const int block_height = SACCADE_REDUCE_MAPS_BLOCK_HEIGHT;
#include "pyr_down.glsl"

layout(local_size_x = 8, local_size_y = 2) in;
layout(push_constant) uniform Params {
    uint feature_table;
    int step;
    int map_level;
    uint pairs;
    uvec2 frame;  // the input's size, which gives every level's map size
    uint pairs_at_step;  // step ≥ 0: the pairs whose centre is at or below it, the first ones;
                         // step < 0: those whose centre is at or above the map level, the last ones
    uint channels;       // feature channels
} pc;

uint src[4], dst[4];
uint lanes = 0u;
ivec2 ds;

vec4 source(uint pixel) { return vec4(ld(src[0] + pixel), ld(src[1] + pixel), ld(src[2] + pixel), ld(src[3] + pixel)); }

// The lanes are maps: each map's four pixels are stored together (st_run).
void store(ivec2 p, int columns, vec4 v0, vec4 v1, vec4 v2, vec4 v3) {
    const uint i = uint(p.y * ds.x + p.x);
    for (int lane = 0; lane < 4; ++lane)  // a constant count: v0[lane] … unrolled
        if (uint(lane) < lanes) st_run(dst[lane] + i, columns, vec4(v0[lane], v1[lane], v2[lane], v3[lane]));
}

// Feature map k's entry: its centre level and its chain's planes.
int center_of(uint entry) { return int(ldu(entry + entry_level)); }

void interpolate_to_map_level() {
    const uint m = gl_WorkGroupID.z, first_pair = pc.pairs - pc.pairs_at_step;
    const uint entry = pc.feature_table + (m / pc.pairs_at_step * pc.pairs + first_pair + m % pc.pairs_at_step) * entry_words;
    const int center = center_of(entry);
    const ivec2 size = ivec2(map_size_at(pc.frame, pc.map_level));
    const uint from = ldu(entry + entry_raw);
    const uint to = chain_plane(ldu(entry + entry_chain), center, pc.map_level, pc.map_level, pc.frame);
    const ivec2 ss = ivec2(ldu(entry + entry_width), ldu(entry + entry_height));
    for (uint i = gl_LocalInvocationIndex; i < uint(size.x * size.y); i += gl_WorkGroupSize.x * gl_WorkGroupSize.y) {
        const ivec2 p = ivec2(int(i) % size.x, int(i) / size.x);
        if (center == pc.map_level) {
            st(to + i, ld(from + i));
            continue;
        }
        const Bilinear b = bilinear(ss, ldexp(1.0, pc.map_level - center), p);
        const float v00 = ld(from + b.i00), v01 = ld(from + b.i01), v10 = ld(from + b.i10), v11 = ld(from + b.i11);
        precise float top = v00 + b.wx * (v01 - v00);
        precise float bottom = v10 + b.wx * (v11 - v10);
        precise float v = top + b.wy * (bottom - top);
        st(to + i, v);
    }
}

void main() {
    if (pc.step < 0) {
        interpolate_to_map_level();
        return;
    }
    // The maps at the step: channel by channel, the pairs whose centre is at or below it.
    const uint maps = pc.channels * pc.pairs_at_step, first = 4u * gl_GlobalInvocationID.z;
    if (first >= maps) return;
    lanes = min(4u, maps - first);
    for (uint lane = 0u; lane < 4u; ++lane) {
        const uint m = first + min(lane, lanes - 1u);  // a lane past the last repeats it, unstored
        const uint k = m / pc.pairs_at_step * pc.pairs + m % pc.pairs_at_step;
        const uint entry = pc.feature_table + k * entry_words;
        const int center = center_of(entry);
        const uint chain = ldu(entry + entry_chain);
        src[lane] = center == pc.step ? ldu(entry + entry_raw) : chain_plane(chain, center, pc.step, pc.map_level, pc.frame);
        dst[lane] = chain_plane(chain, center, pc.step + 1, pc.map_level, pc.frame);
    }
    ds = ivec2(map_size_at(pc.frame, pc.step + 1));
    const ivec2 p0 = ivec2(block_width, block_height) * ivec2(gl_GlobalInvocationID.xy);
    if (p0.x >= ds.x || p0.y >= ds.y) return;
    pyr_down_block(p0, ivec2(map_size_at(pc.frame, pc.step)), ds);
}
