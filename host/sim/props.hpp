// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Textures of the things that stand in the simulated world (BGRA, alpha 0 see-through).
#include <string>

#include <opencv2/core.hpp>

namespace saccade {

// A sign: a square of a strong red with a white field holding ArUco marker `marker_id`. The
// marker's black square is marker_fraction (≤ ½) of the sign's side, in a white field twice
// its side; the signs differ only in the marker.
cv::Mat sign_texture(int marker_id, const std::string& dictionary, double marker_fraction, int side_pixels = 256);

// A bright spot: a white disc, a lamp on a wall.
cv::Mat spot_texture(int side_pixels = 64);

// A person-like silhouette, head and body, seen from the front.
cv::Mat person_texture(int width_pixels = 96, int height_pixels = 272);

}  // namespace saccade
