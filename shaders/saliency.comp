#version 450
// saliency: S = Σ w_f N(F̄_f) / Σ w_f, one workgroup (the map level is small). A zero weight
// skips its map, as the CPU does.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

layout(local_size_x = normalize_group_size) in;
layout(push_constant) uniform Params {
    uint conspicuity;  // Ī, C̄, Ō planes
    uint scratch;      // N(·) of each
    uint out_plane;
    uvec2 size;
    NormalizeParams normalize;
    vec3 weights;  // w_f / Σ w_f
} pc;

void main() {
    const uint n = pc.size.x * pc.size.y;
    for (uint f = 0u; f < 3u; ++f)
        if (pc.weights[f] != 0.0)
            normalize_map(pc.conspicuity + f * n, pc.scratch + f * n, pc.size.x, pc.size.y, pc.normalize);
    for (uint i = gl_LocalInvocationIndex; i < n; i += normalize_group_size) {
        precise float s = 0.0;
        for (uint f = 0u; f < 3u; ++f)
            if (pc.weights[f] != 0.0) s = ld_coherent(pc.scratch + f * n + i) * pc.weights[f] + s;
        st(pc.out_plane + i, s);
    }
}
