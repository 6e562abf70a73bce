#version 450
// gabor: orientation energy sqrt(even² + odd²) on one intensity level, θ = gl_GlobalInvocationID.z.
// Correlation (the kernel not flipped) with reflect-101 borders, as cv::filter2D; the kernels
// are src/cpu/gabor.cpp's make_gabor_kernels, uploaded by the host. Each workgroup first copies
// its tile of the level (with the kernel's apron) and the kernel pair into shared memory: every
// level pixel is then read from the storage buffer about twice instead of side² times.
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
    uint kernels;  // per θ: the even then the odd kernel, side × side each, row-major
    int side;
} pc;

// 46² + 2 · 31² floats: 16 152 bytes, under the 16 384 every device has.
shared float level_tile[max_span * max_span];
shared float even_kernel[max_side * max_side];
shared float odd_kernel[max_side * max_side];

void main() {
    const ivec2 size = ivec2(pc.size);
    const int half_side = pc.side / 2, span = tile + pc.side - 1;
    const ivec2 origin = ivec2(gl_WorkGroupID.xy) * tile - half_side;
    const uint l = gl_LocalInvocationIndex, theta = gl_GlobalInvocationID.z, taps = uint(pc.side * pc.side);
    for (uint i = l; i < uint(span * span); i += uint(tile * tile)) {
        const int ty = int(i) / span, tx = int(i) % span;
        level_tile[i] = ld(pc.src + uint(reflect101(origin.y + ty, size.y) * size.x + reflect101(origin.x + tx, size.x)));
    }
    const uint even = pc.kernels + 2u * theta * taps;
    for (uint i = l; i < taps; i += uint(tile * tile)) {
        even_kernel[i] = ld(even + i);
        odd_kernel[i] = ld(even + taps + i);
    }
    barrier();
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), local = ivec2(gl_LocalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    precise float e = 0.0, o = 0.0;
    for (int ky = 0; ky < pc.side; ++ky)
        for (int kx = 0; kx < pc.side; ++kx) {
            const float v = level_tile[(local.y + ky) * span + local.x + kx];
            const int k = ky * pc.side + kx;
            e += even_kernel[k] * v;
            o += odd_kernel[k] * v;
        }
    precise float energy = sqrt(e * e + o * o);
    st(pc.dst + theta * uint(size.x * size.y) + uint(p.y * size.x + p.x), energy);
}
