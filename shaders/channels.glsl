// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The (I, RG, BY) of one BGR8 pixel (src/cpu/channels.cpp's opponency, in its order of
// operations), shared by channels and channels_pyr_down.

// The intensity under which the normalised r, g, b are 0: a fraction of the frame's max I, which
// channels_max left as a sum of 8-bit values in the header.
float intensity_cut(float intensity_threshold) {
    return intensity_threshold * float(ldu(max_sum_word)) / (3.0 * 255.0);
}

vec4 opponency(uvec3 bgr, float threshold) {
    const float scale = 1.0 / 255.0;
    precise float b = float(bgr.x) * scale, g = float(bgr.y) * scale, r = float(bgr.z) * scale;
    precise float I = (r + g + b) * (1.0 / 3.0);
    // Where I is under the threshold the normalised r, g, b are 0, and with them R, G, B, Y.
    precise float inv = (I > threshold ? 1.0 : 0.0) / max(I, 1e-30);
    precise float rn = r * inv, gn = g * inv, bn = b * inv;
    precise float R = max(0.0, rn - (gn + bn) * 0.5);
    precise float G = max(0.0, gn - (rn + bn) * 0.5);
    precise float B = max(0.0, bn - (rn + gn) * 0.5);
    precise float Y = max(0.0, (rn + gn) * 0.5 - abs(rn - gn) * 0.5 - bn);
    precise float RG = R - G, BY = B - Y;
    return vec4(I, RG, BY, 0.0);
}
