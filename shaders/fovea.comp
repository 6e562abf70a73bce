// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// fovea: the BGR8 frame → F, the mean intensity (r+g+b)/3 of every cell of every level
// (src/cpu/fovea.cpp), and ΔF = F − the previous frame's F, which it keeps for the next frame.
// One invocation per cell; the 8-bit sum is an exact integer, divided once as on the CPU.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "fovea_cells.glsl"
#include "frame.glsl"

layout(local_size_x = 64) in;
layout(push_constant) uniform Params {
    uint frame;     // shaders/frame.glsl
    uint width;     // of the frame, pixels
    uint windows;   // per level x, y, w, h as floats
    uint size;      // cells a level side
    uint levels;
    uint F, difference, previous;  // fovea stacks
    uint primed;    // 1.0 where `previous` holds the F of the same windows, else 0.0
} pc;

void main() {
    const uint cell = gl_GlobalInvocationID.x, per_level = pc.size * pc.size;
    if (cell >= pc.levels * per_level) return;
    const uint k = cell / per_level, j = (cell % per_level) / pc.size, i = cell % pc.size;
    const uint w = pc.windows + 4u * k;
    const int wx = int(ld(w)), wy = int(ld(w + 1u)), ww = int(ld(w + 2u)), wh = int(ld(w + 3u));
    const int n = int(pc.size);
    const int x0 = cell_start(wx, ww, n, int(i)), x1 = cell_start(wx, ww, n, int(i) + 1);
    const int y0 = cell_start(wy, wh, n, int(j)), y1 = cell_start(wy, wh, n, int(j) + 1);
    uint sum = 0u;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const uvec3 bgr = frame_pixel(pc.frame, uint(y) * pc.width + uint(x));
            sum += bgr.x + bgr.y + bgr.z;
        }
    precise float f = float(sum) / float(3u * 255u * uint((x1 - x0) * (y1 - y0)));
    precise float d = ld(pc.primed) != 0.0 ? f - ld(pc.previous + cell) : 0.0;
    st(pc.F + cell, f);
    st(pc.difference + cell, d);
    st(pc.previous + cell, f);
}
