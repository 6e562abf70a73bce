// The uploaded frame: BGR8, rows packed without padding, four bytes to a word.
uint frame_byte(uint frame, uint i) { return (ldu(frame + i / 4u) >> (8u * (i % 4u))) & 0xffu; }
uvec3 frame_pixel(uint frame, uint p) {
    return uvec3(frame_byte(frame, 3u * p), frame_byte(frame, 3u * p + 1u), frame_byte(frame, 3u * p + 2u));
}
