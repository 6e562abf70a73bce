#version 450
// center_surround, stage 2: every feature map brought to the map level, into the last plane of
// its chain (src/vulkan/frame_layout.hpp), where ⊕ adds it and the iterative N(·) works on it.
// step ≥ 0: the maps at level `step` (a feature map whose centre is there, or one made by the step
// before) one level down, [1 4 6 4 1]/16 separable with reflect-101 and 2× decimation, in
// cv::pyrDown's order (the row sums first, then the column): src/cpu/center_surround.cpp's
// to_map_level. step < 0: the maps whose centre is at or above the map level, copied or
// interpolated bilinearly to it. One invocation per output pixel, z the feature map.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(push_constant) uniform Params {
    uint feature_table;
    int step;
    int map_level;
    uvec2 frame;  // the input's size, which gives every level's map size
} pc;

// v2·6 + (v1 + v3)·4 + v0 + v4, the order of cv::pyrDown's sums (and of shaders/pyr_down.glsl).
float taps_1_4_6_4_1(float v0, float v1, float v2, float v3, float v4) {
    precise float r = v2 * 6.0 + (v1 + v3) * 4.0 + v0 + v4;
    return r;
}

float row_taps(uint src, ivec2 size, int y, int x) {
    const uint row = src + uint(reflect101(y, size.y) * size.x);
    return taps_1_4_6_4_1(ld(row + uint(reflect101(x - 2, size.x))), ld(row + uint(reflect101(x - 1, size.x))),
                          ld(row + uint(reflect101(x, size.x))), ld(row + uint(reflect101(x + 1, size.x))),
                          ld(row + uint(reflect101(x + 2, size.x))));
}

void main() {
    const uint entry = pc.feature_table + gl_GlobalInvocationID.z * entry_words;
    const int center = int(ldu(entry + entry_level));
    const uint chain = ldu(entry + entry_chain);
    const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (pc.step >= 0) {
        if (center > pc.step || pc.step >= pc.map_level) return;
        const ivec2 ds = ivec2(map_size_at(pc.frame, pc.step + 1)), ss = ivec2(map_size_at(pc.frame, pc.step));
        if (p.x >= ds.x || p.y >= ds.y) return;
        const uint src = center == pc.step ? ldu(entry + entry_raw) : chain_plane(chain, center, pc.step, pc.map_level, pc.frame);
        const uint dst = chain_plane(chain, center, pc.step + 1, pc.map_level, pc.frame);
        const int x = 2 * p.x, y = 2 * p.y;
        precise float v = taps_1_4_6_4_1(row_taps(src, ss, y - 2, x), row_taps(src, ss, y - 1, x), row_taps(src, ss, y, x),
                                         row_taps(src, ss, y + 1, x), row_taps(src, ss, y + 2, x)) * (1.0 / 256.0);
        st(dst + uint(p.y * ds.x + p.x), v);
        return;
    }
    if (center < pc.map_level) return;
    const ivec2 ds = ivec2(map_size_at(pc.frame, pc.map_level));
    if (p.x >= ds.x || p.y >= ds.y) return;
    const uint src = ldu(entry + entry_raw);
    const uint dst = chain_plane(chain, center, pc.map_level, pc.map_level, pc.frame);
    const ivec2 ss = ivec2(ldu(entry + entry_width), ldu(entry + entry_height));
    if (center == pc.map_level) {
        st(dst + uint(p.y * ds.x + p.x), ld(src + uint(p.y * ss.x + p.x)));
        return;
    }
    const Bilinear b = bilinear(ss, ldexp(1.0, pc.map_level - center), p);
    const float v00 = ld(src + b.i00), v01 = ld(src + b.i01), v10 = ld(src + b.i10), v11 = ld(src + b.i11);
    precise float top = v00 + b.wx * (v01 - v00);
    precise float bottom = v10 + b.wx * (v11 - v10);
    precise float v = top + b.wy * (bottom - top);
    st(dst + uint(p.y * ds.x + p.x), v);
}
