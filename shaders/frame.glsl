// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The uploaded frame: one word per pixel, its bytes B, G, R and a fourth that is not read, rows
// packed without padding (Arena::write_bgrx8). One fetch per pixel: with three bytes a pixel, a
// pixel took up to three.
uvec3 bgr_of(uint word) { return uvec3(word & 0xffu, (word >> 8u) & 0xffu, (word >> 16u) & 0xffu); }

uvec3 frame_pixel(uint frame, uint p) { return bgr_of(ldu(frame + p)); }

// Four pixels at a time, for the passes that read every pixel: pixels 4q … 4q + 3 are the vec4
// of words 4q … 4q + 3 from the frame (whose region holds whole vec4s; past the last pixel it is
// padding).
void frame_quad(uint frame, uint q, out uvec3 bgr[4]) {
    const uvec4 w = ldu4(frame + 4u * q);
    bgr = uvec3[4](bgr_of(w.x), bgr_of(w.y), bgr_of(w.z), bgr_of(w.w));
}
