#version 450
// normalize: N(·) of every feature map in one dispatch, one workgroup per map (the map's row of
// the feature table), the reductions in shared memory.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "normalize.glsl"

layout(local_size_x = 256) in;
layout(push_constant) uniform Params {
    uint feature_table;
    NormalizeParams normalize;
} pc;

void main() {
    const uint entry = pc.feature_table + gl_WorkGroupID.x * entry_words;
    normalize_map(ldu(entry + entry_raw), ldu(entry + entry_normalised), ldu(entry + entry_width),
                  ldu(entry + entry_height), pc.normalize);
}
