#version 450
// gabor: orientation energy sqrt(even² + odd²) on one intensity level, four orientations per
// invocation (θ = 4·gl_GlobalInvocationID.z + lane, as vec4: four channels cost about one).
// Correlation (the kernel not flipped) with reflect-101 borders, as cv::filter2D, each θ's
// products summed in the kernel's row-major order; the kernels are src/cpu/gabor.cpp's
// make_gabor_kernels, uploaded by the host. Each workgroup first copies its tile of the level,
// with the kernel's apron, into shared memory: every level pixel is then read from the storage
// buffer about twice instead of side² times.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

const int tile = 16;
const int max_side = 31;  // gabor.size ≤ 31 (src/config.cpp)
const int max_span = tile + max_side - 1;

layout(local_size_x = tile, local_size_y = tile) in;
layout(push_constant) uniform Params {
    uint src;      // the I plane of the level
    uint dst;      // one plane per orientation
    uvec2 size;
    uint kernels;  // per group of four θ, per tap (row-major): the four even, then the four odd weights
    int side;
    uint orientations;
} pc;

shared float level_tile[max_span * max_span];  // 8 464 bytes

vec4 weights(uint at) { return vec4(ld(at), ld(at + 1u), ld(at + 2u), ld(at + 3u)); }

void main() {
    const ivec2 size = ivec2(pc.size);
    const int half_side = pc.side / 2, span = tile + pc.side - 1;
    const ivec2 origin = ivec2(gl_WorkGroupID.xy) * tile - half_side;
    for (uint i = gl_LocalInvocationIndex; i < uint(span * span); i += uint(tile * tile)) {
        const int ty = int(i) / span, tx = int(i) % span;
        level_tile[i] = ld(pc.src + uint(reflect101(origin.y + ty, size.y) * size.x + reflect101(origin.x + tx, size.x)));
    }
    barrier();
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), local = ivec2(gl_LocalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    const uint group = gl_GlobalInvocationID.z, taps = uint(pc.side * pc.side);
    uint at = pc.kernels + group * taps * 8u;
    precise vec4 e = vec4(0.0), o = vec4(0.0);
    for (int ky = 0; ky < pc.side; ++ky)
        for (int kx = 0; kx < pc.side; ++kx, at += 8u) {
            const float v = level_tile[(local.y + ky) * span + local.x + kx];
            e += weights(at) * v;
            o += weights(at + 4u) * v;
        }
    precise vec4 energy = sqrt(e * e + o * o);
    const uint n = uint(size.x * size.y), pixel = uint(p.y * size.x + p.x);
    for (uint lane = 0u; lane < 4u && 4u * group + lane < pc.orientations; ++lane)
        st(pc.dst + (4u * group + lane) * n + pixel, energy[lane]);
}
