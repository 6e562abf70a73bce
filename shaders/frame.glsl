// The uploaded frame: one word per pixel, its bytes B, G, R and a fourth that is not read, rows
// packed without padding (Arena::write_bgrx8). One fetch per pixel: with three bytes a pixel, a
// pixel took up to three.
uvec3 frame_pixel(uint frame, uint p) {
    const uint w = ldu(frame + p);
    return uvec3(w & 0xffu, (w >> 8u) & 0xffu, (w >> 16u) & 0xffu);
}

// Four pixels at a time, for the passes that read every pixel: pixels 4q … 4q + 3 are the vec4
// of words 4q … 4q + 3 from the frame (whose region holds whole vec4s; past the last pixel it is
// padding).
void frame_quad(uint frame, uint q, out uvec3 bgr[4]) {
    const uvec4 w = ldu4(frame + 4u * q);
    bgr[0] = uvec3(w.x & 0xffu, (w.x >> 8u) & 0xffu, (w.x >> 16u) & 0xffu);
    bgr[1] = uvec3(w.y & 0xffu, (w.y >> 8u) & 0xffu, (w.y >> 16u) & 0xffu);
    bgr[2] = uvec3(w.z & 0xffu, (w.z >> 8u) & 0xffu, (w.z >> 16u) & 0xffu);
    bgr[3] = uvec3(w.w & 0xffu, (w.w >> 8u) & 0xffu, (w.w >> 16u) & 0xffu);
}
