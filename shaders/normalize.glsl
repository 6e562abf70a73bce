// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// N(·) of src/cpu/normalize.cpp by one workgroup of normalize_group_size invocations, with the
// reductions (min, max, the sum, count and largest of the local maxima) in shared memory.
// Include after common.glsl; the including shader declares reduction_group_layout below.
// The size is a specialization constant, 64 unless the host sets it: it does for normalize
// (src/vulkan/kernels.cpp: two SIMD batches on a CPU device). lavapipe runs a barrier by
// switching between all of the group's SIMD batches: the reductions' barriers took half of
// normalize with 256 (1.7 ms → 0.8 at 640 × 480 with 64, and 0.69–0.71 with 16).
layout(constant_id = SACCADE_REDUCTION_GROUP_SIZE_ID) const uint normalize_group_size = SACCADE_REDUCTION_GROUP_SIZE;
#define reduction_group_layout layout(local_size_x = SACCADE_REDUCTION_GROUP_SIZE, local_size_x_id = SACCADE_REDUCTION_GROUP_SIZE_ID) in

// NormalizeConfig (src/vulkan/push_constants.hpp mirrors it).
struct NormalizeParams {
    float ceiling;
    float local_max_threshold;
    float flat_range;
    uint iterative;  // normalize.method iterative: its IterativeBlock's word offset; 0: maxima
};

shared float reduce_a[normalize_group_size];
shared float reduce_b[normalize_group_size];
shared uint reduce_count[normalize_group_size];

// Tree reductions: every invocation calls them (barriers), all get the result.
vec2 reduce_min_max(float lo, float hi) {
    const uint l = gl_LocalInvocationIndex;
    reduce_a[l] = lo;
    reduce_b[l] = hi;
    barrier();
    for (uint s = normalize_group_size / 2u; s > 0u; s >>= 1u) {
        if (l < s) {
            reduce_a[l] = min(reduce_a[l], reduce_a[l + s]);
            reduce_b[l] = max(reduce_b[l], reduce_b[l + s]);
        }
        barrier();
    }
    const vec2 result = vec2(reduce_a[0], reduce_b[0]);
    barrier();  // before the arrays are reused
    return result;
}

// (sum, largest) and count of the local maxima.
void reduce_maxima(inout float sum, inout float largest, inout uint count) {
    const uint l = gl_LocalInvocationIndex;
    reduce_a[l] = sum;
    reduce_b[l] = largest;
    reduce_count[l] = count;
    barrier();
    for (uint s = normalize_group_size / 2u; s > 0u; s >>= 1u) {
        if (l < s) {
            reduce_a[l] += reduce_a[l + s];
            reduce_b[l] = max(reduce_b[l], reduce_b[l + s]);
            reduce_count[l] += reduce_count[l + s];
        }
        barrier();
    }
    sum = reduce_a[0];
    largest = reduce_b[0];
    count = reduce_count[0];
    barrier();
}

void sync_arena() {
    memoryBarrierBuffer();
    barrier();
}

// The local-maximum scan: each invocation walks a strip of this many columns down the map, with
// the rows above, at and below in registers, so that a pixel costs 1.5 reads instead of 9.
const int strip = 4;

// Row y of the strip from column x0, with one column either side; a column outside the map is
// replaced by the clamped one, which is the pixel itself or another neighbour, so that comparing
// with it changes nothing.
void load_strip_row(uint map, int w, int x0, int y, out float row[strip + 2]) {
    for (int j = 0; j < strip + 2; ++j) row[j] = ld(map + uint(y * w + clamp(x0 - 1 + j, 0, w - 1)));
}

void include_in_range(inout float lo, inout float hi, float v, uint word, uint begin, uint end) {
    const bool inside = word >= begin && word < end;
    lo = min(lo, inside ? v : 1.0 / 0.0);
    hi = max(hi, inside ? v : -1.0 / 0.0);
}

// N(·) of the map at src (every invocation of the group calls it and gets the result).
Normalisation normalisation(uint src, uint width, uint height, NormalizeParams params) {
    const float ceiling = params.ceiling;
    const uint n = width * height, l = gl_LocalInvocationIndex;
    // The range four words at a time (lavapipe fetches a vec4 for little more than a word),
    // over the whole vec4s that hold the map: their words outside it are left out.
    float lo = 1.0 / 0.0, hi = -1.0 / 0.0;
    const uint end = src + n;
    for (uint word = (src / 4u + l) * 4u; word < end; word += 4u * normalize_group_size) {
        const vec4 v = ld4(word);
        include_in_range(lo, hi, v.x, word, src, end);
        include_in_range(lo, hi, v.y, word + 1u, src, end);
        include_in_range(lo, hi, v.z, word + 2u, src, end);
        include_in_range(lo, hi, v.w, word + 3u, src, end);
    }
    const vec2 range = reduce_min_max(lo, hi);
    lo = range.x;
    hi = range.y;
    if (!(hi > lo) || hi - lo < params.flat_range) return Normalisation(0.0, 0.0, 0.0);  // uniform over the group
    // Subtract first, then scale: the minimum becomes exactly 0. The local maxima are found on
    // src, before scaling, whose rounding could make neighbours equal (src/cpu/normalize.cpp).
    const float scale = ceiling / (hi - lo);
    const float threshold = params.local_max_threshold * ceiling;
    float sum = 0.0, largest = 0.0;
    uint count = 0u;
    // A local maximum is ≥ each of its 8 neighbours; outside the map there are none (rows clamp
    // like the columns of load_strip_row). The strip's loop has a constant count and selects
    // instead of branching: with a branch, lavapipe took 2 of normalize's 3.4 ms on this scan.
    const int w = int(width), h = int(height);
    for (int x0 = int(l) * strip; x0 < w; x0 += int(normalize_group_size) * strip) {
        float above[strip + 2], row[strip + 2], below[strip + 2];
        load_strip_row(src, w, x0, 0, row);
        above = row;
        for (int y = 0; y < h; ++y) {
            load_strip_row(src, w, x0, min(y + 1, h - 1), below);
            for (int k = 0; k < strip; ++k) {
                const float v = row[k + 1];
                precise float value = (v - lo) * scale;
                const float neighbours = max(max(max(above[k], above[k + 1]), max(above[k + 2], row[k])),
                                             max(max(row[k + 2], below[k]), max(below[k + 1], below[k + 2])));
                const bool is_max = x0 + k < w && !(value < threshold || v < neighbours);
                sum += is_max ? value : 0.0;
                largest = max(largest, is_max ? value : 0.0);
                count += is_max ? 1u : 0u;
            }
            above = row;
            row = below;
        }
    }
    reduce_maxima(sum, largest, count);
    const float m_bar = count > 1u ? (sum - largest) / float(count - 1u) : 0.0;
    precise float factor = (ceiling - m_bar) * (ceiling - m_bar);
    return Normalisation(lo, scale, factor);
}

// N(·) of the map at src into the plane at dst; dst may be src (src is only read until the
// reductions are done, then each pixel by the invocation that writes it).
void normalize_map(uint src, uint dst, uint width, uint height, NormalizeParams params) {
    const Normalisation N = normalisation(src, width, height, params);
    for (uint i = gl_LocalInvocationIndex; i < width * height; i += normalize_group_size) st(dst + i, apply(N, ld(src + i)));
    sync_arena();
}

// The iterative N(·)'s parameters, which the host writes once per frame size
// (src/vulkan/frame_layout.hpp: IterativeField).
struct IterativeBlock {
    uint iterations;
    float c_ex2, c_inh2, C_inh;  // c_ex², c_inh², C_inh
    int excitation_reach, inhibition_reach;
    uint excitation_taps, inhibition_taps;
};

IterativeBlock iterative_block(uint block) {
    const uvec4 a = ldu4(block), b = ldu4(block + 4u);
    return IterativeBlock(a.x, uintBitsToFloat(a.y), uintBitsToFloat(a.z), uintBitsToFloat(a.w), int(b.x), int(b.y), b.z, b.w);
}

// Σ g·v over the taps inside 0 … n − 1 of the line through `first` with `stride` between
// pixels, over Σ g of those taps: src/cpu/normalize_iterative.cpp's clean_filter, in its order.
float clean_filter(uint taps, int reach, uint first, uint stride, int at, int n) {
    precise float sum = 0.0;
    precise float weight = 0.0;
    for (int j = -reach; j <= reach; ++j) {
        const int i = at + j;
        if (i < 0 || i >= n) continue;
        const float g = ld(taps + uint(abs(j)));
        sum += g * ld_coherent(first + uint(i) * stride);
        weight += g;
    }
    precise float v = sum / weight;
    return v;
}

// The iterative N(·) of src/cpu/normalize_iterative.cpp of the map at `map`, in place, by the
// whole workgroup: scaled to [0, ceiling], then `iterations` times M ← max(M + c_ex²·G_ex ∗ M −
// c_inh²·G_inh ∗ M − C_inh·max(M), 0). `scratch`: two planes of the map's size (the map filtered
// along its rows by each Gaussian). Reads what this dispatch wrote, so through ld_coherent.
void normalize_iterative_map(uint map, uint width, uint height, NormalizeParams params, uint scratch) {
    const uint n = width * height, l = gl_LocalInvocationIndex;
    float lo = 1.0 / 0.0, hi = -1.0 / 0.0;
    for (uint i = l; i < n; i += normalize_group_size) {
        const float v = ld_coherent(map + i);
        lo = min(lo, v);
        hi = max(hi, v);
    }
    const vec2 range = reduce_min_max(lo, hi);
    const bool is_flat = !(range.y > range.x) || range.y - range.x < params.flat_range;
    const float scale = is_flat ? 0.0 : params.ceiling / (range.y - range.x);
    for (uint i = l; i < n; i += normalize_group_size) {
        precise float v = (ld_coherent(map + i) - range.x) * scale;
        st(map + i, is_flat ? 0.0 : v);
    }
    sync_arena();
    if (is_flat) return;  // uniform over the group
    const IterativeBlock b = iterative_block(params.iterative);
    const uint rows_ex = scratch, rows_inh = scratch + (n + 3u) / 4u * 4u;
    const int w = int(width), h = int(height);
    for (uint iteration = 0u; iteration < b.iterations; ++iteration) {
        float peak = -1.0 / 0.0;
        for (uint i = l; i < n; i += normalize_group_size) peak = max(peak, ld_coherent(map + i));
        precise float inhibition_of_all = b.C_inh * reduce_min_max(peak, peak).y;
        for (uint i = l; i < n; i += normalize_group_size) {
            const int x = int(i) % w, y = int(i) / w;
            const uint row = map + uint(y * w);
            st(rows_ex + i, clean_filter(b.excitation_taps, b.excitation_reach, row, 1u, x, w));
            st(rows_inh + i, clean_filter(b.inhibition_taps, b.inhibition_reach, row, 1u, x, w));
        }
        sync_arena();
        for (uint i = l; i < n; i += normalize_group_size) {
            const int x = int(i) % w, y = int(i) / w;
            const float ex = clean_filter(b.excitation_taps, b.excitation_reach, rows_ex + uint(x), width, y, h);
            const float inh = clean_filter(b.inhibition_taps, b.inhibition_reach, rows_inh + uint(x), width, y, h);
            precise float v = ld_coherent(map + i) + b.c_ex2 * ex - b.c_inh2 * inh - inhibition_of_all;
            st(map + i, max(v, 0.0));
        }
        sync_arena();
    }
}
