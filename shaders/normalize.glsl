// N(·) of src/cpu/normalize.cpp by one workgroup of normalize_group_size invocations, with the
// reductions (min, max, the sum, count and largest of the local maxima) in shared memory.
// Include after common.glsl; the including shader declares local_size_x = normalize_group_size.
const int normalize_group_side = 16;  // the group also works as a 16 × 16 square
const uint normalize_group_size = uint(normalize_group_side * normalize_group_side);

// NormalizeConfig (src/vulkan/push_constants.hpp mirrors it).
struct NormalizeParams {
    float M;
    float local_max_threshold;
    float flat_range;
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

// ≥ each of its 8 neighbours; outside the map there are none (−∞).
bool is_local_max(uint map, int w, int h, int x, int y, float v) {
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            if (v < ld(map + uint(ny * w + nx))) return false;
        }
    return true;
}

// src may equal dst (in place).
void normalize_map(uint src, uint dst, uint width, uint height, NormalizeParams params) {
    const float M = params.M;
    const uint n = width * height, l = gl_LocalInvocationIndex;
    float lo = 1.0 / 0.0, hi = -1.0 / 0.0;
    for (uint i = l; i < n; i += normalize_group_size) {
        const float v = ld(src + i);
        lo = min(lo, v);
        hi = max(hi, v);
    }
    const vec2 range = reduce_min_max(lo, hi);
    lo = range.x;
    hi = range.y;
    if (!(hi > lo) || hi - lo < params.flat_range) {  // uniform over the workgroup
        for (uint i = l; i < n; i += normalize_group_size) st(dst + i, 0.0);
        sync_arena();
        return;
    }
    // Subtract first, then scale: the minimum becomes exactly 0. The local maxima are found on
    // src, before scaling, whose rounding could make neighbours equal (src/cpu/normalize.cpp).
    // src is only read until the reduction is done, so that dst may be src.
    const float scale = M / (hi - lo);
    const float threshold = params.local_max_threshold * M;
    float sum = 0.0, largest = 0.0;
    uint count = 0u;
    // The group as a square over the map, so that no pixel needs a division for its x and y.
    const int side = normalize_group_side, w = int(width), h = int(height);
    for (int y = int(l) / side; y < h; y += side)
        for (int x = int(l) % side; x < w; x += side) {
            const float v = ld(src + uint(y * w + x));
            precise float value = (v - lo) * scale;
            if (value < threshold || !is_local_max(src, w, h, x, y, v)) continue;
            sum += value;
            largest = max(largest, value);
            ++count;
        }
    reduce_maxima(sum, largest, count);
    const float m_bar = count > 1u ? (sum - largest) / float(count - 1u) : 0.0;
    precise float factor = (M - m_bar) * (M - m_bar);
    for (uint i = l; i < n; i += normalize_group_size) {
        precise float value = (ld(src + i) - lo) * scale;
        precise float v = value * factor;
        st(dst + i, v);
    }
    sync_arena();
}
