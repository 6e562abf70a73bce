// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// One level from the one above, [1 4 6 4 1]/16 separable, reflect-101, 2× decimation, in
// cv::pyrDown's order of operations (rows first, then the column); four channels at once, as
// vec4s. The including shader defines source(): pixel i (row-major) of the level above, wherever
// it comes from, and store(): the outputs v0 … v3 of pixels p to p + (3, 0), wherever they go,
// of which the first `columns` are inside the level.
vec4 source(uint pixel);
void store(ivec2 p, int columns, vec4 v0, vec4 v1, vec4 v2, vec4 v3);

// One invocation makes a block of block_width × block_height outputs (src/vulkan/push_constants.hpp),
// walking down it: each source row that the block reads is filtered along x once, and the column
// filter slides over the last five, so that a source pixel is read, or made by channels_pyr_down,
// 1.4 times instead of 1.9 with 4 × 4 blocks (1.6 with 4 × 8). The includer declares
// block_height, the kernel's. On lavapipe at 640 × 480, 4 × 32 took pyr_down less time than
// 4 × 4 or 4 × 8; channels_pyr_down took 1.06-1.12 ms with 4 × 8 or 4 × 4 and 1.36 with 4 × 32
// (1.6-1.7 and 2.2 in the machine's slow state). The rows are named variables, not arrays, and
// so block_width is 4 by the fields of Row and Columns.
const int block_width = SACCADE_PYR_DOWN_BLOCK_WIDTH;

// A source row filtered along x, at the block's four output columns.
struct Row {
    vec4 o0, o1, o2, o3;
};

// The 11 source columns of a block, reflected at the borders.
struct Columns {
    uint c0, c1, c2, c3, c4, c5, c6, c7, c8, c9, c10;
};

Columns block_columns(int x0, int width) {
    const int x = 2 * x0 - 2;
    return Columns(uint(reflect101(x, width)), uint(reflect101(x + 1, width)), uint(reflect101(x + 2, width)),
                   uint(reflect101(x + 3, width)), uint(reflect101(x + 4, width)), uint(reflect101(x + 5, width)),
                   uint(reflect101(x + 6, width)), uint(reflect101(x + 7, width)), uint(reflect101(x + 8, width)),
                   uint(reflect101(x + 9, width)), uint(reflect101(x + 10, width)));
}

vec4 taps_1_4_6_4_1(vec4 v0, vec4 v1, vec4 v2, vec4 v3, vec4 v4) {
    precise vec4 r = v2 * 6.0 + (v1 + v3) * 4.0 + v0 + v4;
    return r;
}

// Source row y (reflected), filtered along x.
Row filter_row(int y, ivec2 ss, Columns c) {
    const uint start = uint(reflect101(y, ss.y) * ss.x);
    const vec4 v0 = source(start + c.c0), v1 = source(start + c.c1), v2 = source(start + c.c2), v3 = source(start + c.c3),
               v4 = source(start + c.c4), v5 = source(start + c.c5), v6 = source(start + c.c6), v7 = source(start + c.c7),
               v8 = source(start + c.c8), v9 = source(start + c.c9), v10 = source(start + c.c10);
    return Row(taps_1_4_6_4_1(v0, v1, v2, v3, v4), taps_1_4_6_4_1(v2, v3, v4, v5, v6), taps_1_4_6_4_1(v4, v5, v6, v7, v8),
               taps_1_4_6_4_1(v6, v7, v8, v9, v10));
}

// store() for a plane of vec4s `width` pixels wide: the block's outputs at p … p + (columns − 1, 0).
void store_vec4s(uint plane, int width, ivec2 p, int columns, vec4 v0, vec4 v1, vec4 v2, vec4 v3) {
    const uint at = plane + 4u * uint(p.y * width + p.x);
    st4(at, v0);
    if (columns > 1) st4(at + 4u, v1);
    if (columns > 2) st4(at + 8u, v2);
    if (columns > 3) st4(at + 12u, v3);
}

vec4 filter_column(vec4 r0, vec4 r1, vec4 r2, vec4 r3, vec4 r4) {
    precise vec4 v = taps_1_4_6_4_1(r0, r1, r2, r3, r4) * (1.0 / 256.0);
    return v;
}

// The block's outputs from p0 (coordinates inside ds): output row y filters source rows
// 2y − 2 … 2y + 2, the last three of which the next output row filters again.
void pyr_down_block(ivec2 p0, ivec2 ss, ivec2 ds) {
    const Columns c = block_columns(p0.x, ss.x);
    int y = 2 * p0.y - 2;
    Row r0 = filter_row(y, ss, c), r1 = filter_row(y + 1, ss, c), r2 = filter_row(y + 2, ss, c), r3 = filter_row(y + 3, ss, c),
        r4 = filter_row(y + 4, ss, c);
    for (int oy = 0; oy < block_height; ++oy) {  // the caller and the loop's end keep p inside ds
        const ivec2 p = p0 + ivec2(0, oy);
        store(p, min(block_width, ds.x - p.x), filter_column(r0.o0, r1.o0, r2.o0, r3.o0, r4.o0),
              filter_column(r0.o1, r1.o1, r2.o1, r3.o1, r4.o1), filter_column(r0.o2, r1.o2, r2.o2, r3.o2, r4.o2),
              filter_column(r0.o3, r1.o3, r2.o3, r3.o3, r4.o3));
        if (oy + 1 == block_height || p.y + 1 >= ds.y) return;
        y += 2;
        r0 = r2;
        r1 = r3;
        r2 = r4;
        r3 = filter_row(y + 3, ss, c);
        r4 = filter_row(y + 4, ss, c);
    }
}
