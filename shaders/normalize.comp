#version 450
// normalize: N(·) of every feature map in one dispatch, one workgroup per map (the map's row of
// the feature table), the reductions in shared memory. N(·) goes into the map's entry, not into a
// plane: across_scale_sum applies it as it reads the map, which saves writing and reading every
// normalised pixel.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

layout(local_size_x = normalize_group_size) in;
layout(push_constant) uniform Params {
    uint feature_table;
    NormalizeParams normalize;
} pc;

void main() {
    const uint entry = pc.feature_table + gl_WorkGroupID.x * entry_words;
    const Normalisation N = normalisation(ldu(entry + entry_raw), ldu(entry + entry_width), ldu(entry + entry_height), pc.normalize);
    if (gl_LocalInvocationIndex != 0u) return;
    st(entry + entry_lo, N.lo);
    st(entry + entry_scale, N.scale);
    st(entry + entry_factor, N.factor);
}
