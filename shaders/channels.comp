#version 450
// channels, stage 2: BGR8 → (I, RG, BY) of pyramid level 0 as vec4s (src/cpu/channels.cpp).
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "frame.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform Params {
    uint frame;      // word offset of the BGR8 bytes
    uint out_plane;  // vec4s (I, RG, BY, 0), one per pixel
    uint pixels;
    float intensity_threshold;
} pc;

void main() {
    const uint q = gl_GlobalInvocationID.x;  // pixels 4q … 4q + 3
    if (4u * q >= pc.pixels) return;
    const float threshold = pc.intensity_threshold * float(ldu(max_sum_word)) / (3.0 * 255.0);
    const float scale = 1.0 / 255.0;
    uvec3 quad[4];
    frame_quad(pc.frame, q, quad);
    for (uint k = 0u; k < 4u && 4u * q + k < pc.pixels; ++k) {
        const uvec3 bgr = quad[k];
        precise float b = float(bgr.x) * scale, g = float(bgr.y) * scale, r = float(bgr.z) * scale;
        precise float I = (r + g + b) * (1.0 / 3.0);
        // Where I is under the threshold the normalised r, g, b are 0, and with them R, G, B, Y.
        precise float inv = (I > threshold ? 1.0 : 0.0) / max(I, 1e-30);
        precise float rn = r * inv, gn = g * inv, bn = b * inv;
        precise float R = max(0.0, rn - (gn + bn) * 0.5);
        precise float G = max(0.0, gn - (rn + bn) * 0.5);
        precise float B = max(0.0, bn - (rn + gn) * 0.5);
        precise float Y = max(0.0, (rn + gn) * 0.5 - abs(rn - gn) * 0.5 - bn);
        precise float RG = R - G, BY = B - Y;
        st4(pc.out_plane + 4u * (4u * q + k), vec4(I, RG, BY, 0.0));
    }
}
