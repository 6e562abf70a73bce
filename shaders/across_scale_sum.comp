#version 450
// across_scale_sum: ⊕ of normalised feature maps at the map level, z selecting the sum, each map
// normalised as it is read, with the N(·) that the normalize pass left in its feature-table entry:
// z = 0: Ī = ⊕ N(I); z = 1: C̄ = ⊕ [N(RG) + N(BY)]; z = 2 + θ: ⊕ N(O_θ), normalised and summed
// into Ō by across_scale_sum_orientation. Maps are added in the CPU engine's order.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

// interpolate_level of the map's N(·) (common.glsl's bilinear), N applied to each sample.
float interpolate_normalised(uint src, Normalisation N, ivec2 size, float scale, ivec2 p) {
    const Bilinear b = bilinear(size, scale, p);
    const float v00 = apply(N, ld(src + b.i00)), v01 = apply(N, ld(src + b.i01));
    const float v10 = apply(N, ld(src + b.i10)), v11 = apply(N, ld(src + b.i11));
    precise float top = v00 + b.wx * (v01 - v00);
    precise float bottom = v10 + b.wx * (v11 - v10);
    precise float v = top + b.wy * (bottom - top);
    return v;
}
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
        // The entry as two vec4s (entries are 8 words, on whole vec4s): fewer fetches.
        const uint entry = pc.feature_table + k * entry_words;
        const uvec4 plane = ldu4(entry + entry_raw);
        const vec4 normalisation = ld4(entry + entry_lo);
        const uint map = plane[entry_raw];
        const ivec2 size = ivec2(plane[entry_width], plane[entry_height]);
        const int level = int(plane[entry_level]);
        const Normalisation N = Normalisation(normalisation[entry_lo - 4u], normalisation[entry_scale - 4u],
                                              normalisation[entry_factor - 4u]);
        sum += level == pc.map_level ? apply(N, ld(map + uint(p.y * size.x + p.x)))
                                     : interpolate_normalised(map, N, size, ldexp(1.0, pc.map_level - level), p);
    }
    const uint out_plane = z < 2u ? pc.conspicuity + z * n : pc.orientation_sums + (z - 2u) * n;
    st(out_plane + uint(p.y) * pc.size.x + uint(p.x), sum);
}
