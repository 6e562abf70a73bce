#version 450
// gabor: orientation energy sqrt(even² + odd²) on one intensity level, θ = gl_GlobalInvocationID.z.
// Correlation (the kernel not flipped) with reflect-101 borders, as cv::filter2D; the kernels
// are src/cpu/gabor.cpp's make_gabor_kernels, uploaded by the host.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint src;      // the I plane of the level
    uint dst;      // one plane per orientation
    uvec2 size;
    uint kernels;  // per θ: the even then the odd kernel, side × side each, row-major
    int side;
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy), size = ivec2(pc.size);
    if (p.x >= size.x || p.y >= size.y) return;
    const uint theta = gl_GlobalInvocationID.z, taps = uint(pc.side * pc.side);
    const uint even = pc.kernels + 2u * theta * taps, odd = even + taps;
    const int half_side = pc.side / 2;
    float e = 0.0, o = 0.0;
    for (int ky = 0; ky < pc.side; ++ky) {
        const uint row = pc.src + uint(reflect101(p.y + ky - half_side, size.y) * size.x);
        for (int kx = 0; kx < pc.side; ++kx) {
            const float v = ld(row + uint(reflect101(p.x + kx - half_side, size.x)));
            const uint k = uint(ky * pc.side + kx);
            e += ld(even + k) * v;
            o += ld(odd + k) * v;
        }
    }
    st(pc.dst + theta * uint(size.x * size.y) + uint(p.y * size.x + p.x), sqrt(e * e + o * o));
}
