#version 450
// across_scale_sum: ⊕ of normalised feature maps at the map level, z selecting the sum:
// z = 0: Ī = ⊕ N(I); z = 1: C̄ = ⊕ [N(RG) + N(BY)]; z = 2 + θ: ⊕ N(O_θ), normalised and summed
// into Ō by across_scale_sum_orientation. Maps are added in the CPU engine's order.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;
layout(push_constant) uniform Params {
    uint feature_table;
    uint pairs;
    int map_level;
    uvec2 size;
    uint conspicuity;       // Ī, C̄, Ō planes
    uint orientation_sums;  // one plane per θ
} pc;

void main() {
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= int(pc.size.x) || p.y >= int(pc.size.y)) return;
    const uint z = gl_GlobalInvocationID.z, n = pc.size.x * pc.size.y;
    const uint first = z == 0u ? 0u : (z == 1u ? pc.pairs : (z + 1u) * pc.pairs);
    const uint count = z == 1u ? 2u * pc.pairs : pc.pairs;
    precise float sum = 0.0;
    for (uint k = first; k < first + count; ++k) {
        const uint entry = pc.feature_table + k * entry_words;
        const uint map = ldu(entry + entry_normalised);
        const ivec2 size = ivec2(ldu(entry + entry_width), ldu(entry + entry_height));
        const int level = int(ldu(entry + entry_level));
        sum += level == pc.map_level ? ld(map + uint(p.y * size.x + p.x))
                                     : interpolate(map, size, ldexp(1.0, pc.map_level - level), p);
    }
    const uint out_plane = z < 2u ? pc.conspicuity + z * n : pc.orientation_sums + (z - 2u) * n;
    st(out_plane + uint(p.y) * pc.size.x + uint(p.x), sum);
}
