#version 450
// gabor: orientation energy sqrt(even² + odd²) on one intensity level, four orientations per
// invocation (θ = 4·gl_GlobalInvocationID.z + lane, as vec4: four channels cost about one).
// Correlation (the kernel not flipped) with reflect-101 borders, as cv::filter2D, each θ's
// products summed in the kernel's row-major order; the kernels are src/cpu/gabor.cpp's
// make_gabor_kernels, uploaded by the host. Each workgroup copies its tile of the level, with
// the kernel's apron, and the weights, a chunk of kernel rows at a time, into shared memory:
// every level pixel and weight is then read from the storage buffer a few times per workgroup
// instead of once per invocation and tap.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

const int tile = 16;
const int max_side = 31;  // gabor.size ≤ 31 (src/config.cpp)
const int max_span = tile + max_side - 1;

layout(local_size_x = tile, local_size_y = tile) in;
layout(push_constant) uniform Params {
    uint src;      // the level's vec4 plane (I, RG, BY, 0): I is read
    uint dst;      // one plane per orientation
    uvec2 size;
    uint kernels;  // per group of four θ, per tap (row-major): the four even, then the four odd weights
    int side;
    uint orientations;
} pc;

// 8 464 + 2 · 16 · 247 = 16 368 bytes: under the 16 384 every device has.
shared float level_tile[max_span * max_span];
const int max_chunk_taps = 247;
shared vec4 even_chunk[max_chunk_taps], odd_chunk[max_chunk_taps];

vec4 weights(uint at) { return vec4(ld(at), ld(at + 1u), ld(at + 2u), ld(at + 3u)); }

void main() {
    const ivec2 size = ivec2(pc.size);
    const int half_side = pc.side / 2, span = tile + pc.side - 1;
    const ivec2 origin = ivec2(gl_WorkGroupID.xy) * tile - half_side;
    for (uint i = gl_LocalInvocationIndex; i < uint(span * span); i += uint(tile * tile)) {
        const int ty = int(i) / span, tx = int(i) % span;
        level_tile[i] = ld(pc.src + 4u * uint(reflect101(origin.y + ty, size.y) * size.x + reflect101(origin.x + tx, size.x)));
    }
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), local = ivec2(gl_LocalInvocationID.xy);
    const bool inside = p.x < size.x && p.y < size.y;  // all invocations take part in the barriers
    const uint group = gl_GlobalInvocationID.z, taps = uint(pc.side * pc.side);
    const int rows_per_chunk = max_chunk_taps / pc.side;
    precise vec4 e = vec4(0.0), o = vec4(0.0);
    for (int first_row = 0; first_row < pc.side; first_row += rows_per_chunk) {
        const int rows = min(rows_per_chunk, pc.side - first_row);
        const uint chunk_taps = uint(rows * pc.side);
        barrier();  // the tile is written, the previous chunk consumed
        for (uint i = gl_LocalInvocationIndex; i < chunk_taps; i += uint(tile * tile)) {
            const uint at = pc.kernels + (group * taps + uint(first_row * pc.side) + i) * 8u;
            even_chunk[i] = weights(at);
            odd_chunk[i] = weights(at + 4u);
        }
        barrier();
        if (!inside) continue;
        int k = 0;
        for (int ky = 0; ky < rows; ++ky) {
            const int row = (local.y + first_row + ky) * span + local.x;
            for (int kx = 0; kx < pc.side; ++kx, ++k) {
                const float v = level_tile[row + kx];
                e += even_chunk[k] * v;
                o += odd_chunk[k] * v;
            }
        }
    }
    if (!inside) return;
    precise vec4 energy = sqrt(e * e + o * o);
    const uint n = uint(size.x * size.y), pixel = uint(p.y * size.x + p.x);
    for (uint lane = 0u; lane < 4u && 4u * group + lane < pc.orientations; ++lane)
        st(pc.dst + (4u * group + lane) * n + pixel, energy[lane]);
}
