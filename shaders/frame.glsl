// The uploaded frame: BGR8, rows packed without padding, four bytes to a word.
uint frame_byte(uint frame, uint i) { return (ldu(frame + i / 4u) >> (8u * (i % 4u))) & 0xffu; }
uvec3 frame_pixel(uint frame, uint p) {
    return uvec3(frame_byte(frame, 3u * p), frame_byte(frame, 3u * p + 1u), frame_byte(frame, 3u * p + 2u));
}

// Four pixels at a time, for the passes that read every pixel: pixels 4q … 4q + 3 are the 12
// bytes of words 3q … 3q + 2 (the frame's region holds whole quads; past the last pixel it is
// padding).
void frame_quad(uint frame, uint q, out uvec3 bgr[4]) {
    const uvec3 w = uvec3(ldu(frame + 3u * q), ldu(frame + 3u * q + 1u), ldu(frame + 3u * q + 2u));
    const uint bytes[12] = uint[12](w.x & 0xffu, (w.x >> 8u) & 0xffu, (w.x >> 16u) & 0xffu, w.x >> 24u,
                                    w.y & 0xffu, (w.y >> 8u) & 0xffu, (w.y >> 16u) & 0xffu, w.y >> 24u,
                                    w.z & 0xffu, (w.z >> 8u) & 0xffu, (w.z >> 16u) & 0xffu, w.z >> 24u);
    for (int k = 0; k < 4; ++k) bgr[k] = uvec3(bytes[3 * k], bytes[3 * k + 1], bytes[3 * k + 2]);
}
