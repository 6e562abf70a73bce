// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Shared by every pass shader: the one storage buffer (the arena) that holds every plane of a
// frame, addressed in 32-bit words; offsets come from the push constants and the feature table.
// Every plane is float32 except the frame's BGRX words and the header words.
// The arena is bound four times (src/vulkan/kernels.hpp): storage buffers for writing, texel
// buffers for reading, each of words and of vec4s (four words at a time, at word offsets that are
// multiples of 4). Mesa 22.3's lavapipe loads and stores a storage buffer one invocation at a
// time, but fetches texels for all invocations at once (DESIGN.md: 1.4× faster, 2.3× as vec4);
// GPUs read texel buffers through their texture caches. A texel fetch need not see what the same
// dispatch wrote: data written by other invocations of this dispatch is read with ld_coherent.
layout(std430, set = 0, binding = 0) coherent buffer Arena { uint words[]; };
layout(set = 0, binding = 1) uniform usamplerBuffer arena_words;
layout(std430, set = 0, binding = 2) buffer ArenaQuads { uvec4 quads[]; };
layout(set = 0, binding = 3) uniform usamplerBuffer arena_quads;

#include "saccade_layout.h"  // the constants shared with the C++ side

// The header at the start of the arena.
const uint max_sum_word = SACCADE_MAX_SUM_WORD;
const uint primed_word = SACCADE_PRIMED_WORD;

// The feature table: entry_words per feature map.
const uint entry_words = SACCADE_ENTRY_WORDS;
const uint entry_raw = SACCADE_ENTRY_RAW, entry_width = SACCADE_ENTRY_WIDTH, entry_height = SACCADE_ENTRY_HEIGHT,
           entry_level = SACCADE_ENTRY_LEVEL, entry_lo = SACCADE_ENTRY_LO, entry_scale = SACCADE_ENTRY_SCALE,
           entry_factor = SACCADE_ENTRY_FACTOR, entry_chain = SACCADE_ENTRY_CHAIN;

// The maps' size at `level` of a frame of `frame` pixels: the pixels of the level inside the
// frame, ⌈frame / 2^level⌉ (src/feature_maps.hpp).
uvec2 map_size_at(uvec2 frame, int level) { return ((frame - 1u) >> uint(level)) + 1u; }

// Plane `level` of a feature map's chain (src/vulkan/frame_layout.hpp, EntryField): the chain's
// planes from min(c + 1, map level) on, one after the other on whole vec4s.
uint chain_plane(uint chain, int center, int level, int map_level, uvec2 frame) {
    uint at = chain;
    for (int l = min(center + 1, map_level); l < level; ++l) {
        const uvec2 size = map_size_at(frame, l);
        at += (size.x * size.y + 3u) / 4u * 4u;
    }
    return at;
}

// N(·) of a map as an affine map of its values: N(v) = ((v − lo)·scale)·factor, in
// src/cpu/normalize.cpp's order of operations; all three are 0 for a flat map.
struct Normalisation {
    float lo, scale, factor;
};

vec4 apply(Normalisation N, vec4 v) {
    precise vec4 value = (v - N.lo) * N.scale;
    precise vec4 result = value * N.factor;
    return result;
}

float apply(Normalisation N, float v) { return apply(N, vec4(v)).x; }

uint ldu(uint i) { return texelFetch(arena_words, int(i)).x; }
float ld(uint i) { return uintBitsToFloat(ldu(i)); }
float ld_coherent(uint i) { return uintBitsToFloat(words[i]); }
void st(uint i, float v) { words[i] = floatBitsToUint(v); }
uvec4 ldu4(uint i) { return texelFetch(arena_quads, int(i / 4u)); }
vec4 ld4(uint i) { return uintBitsToFloat(ldu4(i)); }
void st4(uint i, vec4 v) { quads[i / 4u] = floatBitsToUint(v); }

// The first `count` of four consecutive words of one plane (the others 0): one vec4 fetch where
// the four are a whole vec4, else word by word.
vec4 ld_run(uint i, int count) {
    if (count == 4 && i % 4u == 0u) return ld4(i);
    return vec4(ld(i), count > 1 ? ld(i + 1u) : 0.0, count > 2 ? ld(i + 2u) : 0.0, count > 3 ? ld(i + 3u) : 0.0);
}

// The first `count` of four consecutive words of one plane: one vec4 store where the four are a
// whole vec4 (lavapipe stores a vec4 for little more than a word), else word by word.
void st_run(uint i, int count, vec4 v) {
    if (count == 4 && i % 4u == 0u) {
        st4(i, v);
        return;
    }
    for (int k = 0; k < 4; ++k)  // a constant count: v[k] unrolled
        if (k < count) st(i + uint(k), v[k]);
}

// OpenCV's BORDER_REFLECT_101 (borderInterpolate), repeated for kernels wider than the level.
int reflect101(int p, int n) {
    if (n == 1) return 0;
    while (p < 0 || p >= n) p = p < 0 ? -p : 2 * n - 2 - p;
    return p;
}

// interpolate_level of src/cpu/interpolate.cpp for one destination pixel: pixel i samples the
// source at i·scale (scale = 2^−levels_up), clamped to the last pixel, bilinear. `precise`
// keeps the compiler from fusing into FMAs, so that the result is the CPU's bit for bit.
struct Bilinear {
    uint i00, i01, i10, i11;  // the four source pixels: row y0 or y1, column x0 or x1
    float wx, wy;
};

Bilinear bilinear(ivec2 size, float scale, ivec2 p) {
    precise float sx = min(float(p.x) * scale, float(size.x - 1));
    precise float sy = min(float(p.y) * scale, float(size.y - 1));
    const int x0 = int(sx), y0 = int(sy);
    const int x1 = min(x0 + 1, size.x - 1), y1 = min(y0 + 1, size.y - 1);
    precise float wx = sx - float(x0);
    precise float wy = sy - float(y0);
    return Bilinear(uint(y0 * size.x + x0), uint(y0 * size.x + x1), uint(y1 * size.x + x0), uint(y1 * size.x + x1), wx, wy);
}

// Of a plane of vec4s, the four channels at once, from the four texels of `t`: those of a pixel
// before, fetched again only where this pixel's differ. Pixels next to each other interpolate
// between the same texels wherever the source is coarser than them (scale ≤ 1/2 for a run of two,
// ≤ 1/4 for four), and lavapipe pays a fetch per pixel as much as the arithmetic.
struct Texels {
    uvec4 at;  // i00, i01, i10, i11
    vec4 v00, v01, v10, v11;
};

Texels no_texels() { return Texels(uvec4(0xffffffffu), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0)); }

vec4 interpolate4(inout Texels t, uint src, ivec2 size, float scale, ivec2 p) {
    const Bilinear b = bilinear(size, scale, p);
    const uvec4 at = uvec4(b.i00, b.i01, b.i10, b.i11);
    if (any(notEqual(at, t.at))) t = Texels(at, ld4(src + 4u * b.i00), ld4(src + 4u * b.i01), ld4(src + 4u * b.i10), ld4(src + 4u * b.i11));
    precise vec4 top = t.v00 + b.wx * (t.v01 - t.v00);
    precise vec4 bottom = t.v10 + b.wx * (t.v11 - t.v10);
    precise vec4 v = top + b.wy * (bottom - top);
    return v;
}
