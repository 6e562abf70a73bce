// One level of the (I, RG, BY) pyramid from the one above, [1 4 6 4 1]/16 separable, reflect-101,
// 2× decimation, in cv::pyrDown's order of operations (rows first, then the column); the three
// channels at once, as vec4s. The including shader defines source(): pixel i (row-major) of the
// level above, wherever it comes from.
vec4 source(uint pixel);

// The side of the square of outputs that one invocation makes (pyr_down_block in
// src/vulkan/vulkan_engine.cpp): the larger, the fewer source pixels are read, or made by
// channels_pyr_down, more than once. 4 × 4 was faster than 2 × 2 on lavapipe.
const int block = 4;
const int footprint = 2 * block + 3;  // source pixels along each side of a block

// The block × block outputs from p0 (coordinates inside ds): their 5 × 5 footprints overlap in
// footprint × footprint source pixels.
void pyr_down_block(ivec2 p0, ivec2 ss, ivec2 ds, uint dst) {
    uint cols[footprint];
    uint row_starts[footprint];  // in pixels
    for (int k = 0; k < footprint; ++k) {
        cols[k] = uint(reflect101(2 * p0.x + k - 2, ss.x));
        row_starts[k] = uint(reflect101(2 * p0.y + k - 2, ss.y) * ss.x);
    }
    vec4 rows[block][footprint];  // per output column, the source rows filtered along x
    for (int k = 0; k < footprint; ++k) {
        vec4 v[footprint];
        for (int j = 0; j < footprint; ++j) v[j] = source(row_starts[k] + cols[j]);
        for (int o = 0; o < block; ++o) {
            precise vec4 r = v[2 * o + 2] * 6.0 + (v[2 * o + 1] + v[2 * o + 3]) * 4.0 + v[2 * o] + v[2 * o + 4];
            rows[o][k] = r;
        }
    }
    for (int oy = 0; oy < block; ++oy)
        for (int ox = 0; ox < block; ++ox) {
            const ivec2 p = p0 + ivec2(ox, oy);
            if (p.x >= ds.x || p.y >= ds.y) continue;
            const int k = 2 * oy;
            precise vec4 v = (rows[ox][k + 2] * 6.0 + (rows[ox][k + 1] + rows[ox][k + 3]) * 4.0 + rows[ox][k] + rows[ox][k + 4]) *
                             (1.0 / 256.0);
            st4(dst + 4u * uint(p.y * ds.x + p.x), v);
        }
}
