// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Gonçalves' multi-resolution fovea (model: goncalves): levels of size × size cells, level 0
// the whole image, the last one an unsampled size × size window around the fovea centre, and the
// attentional feature maps on it. Every map of the fovea is one CV_32F (levels·size) × size
// image: level k is rows k·size … (k+1)·size − 1.
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "saccade/export.hpp"
#include "saccade/pass_time.hpp"

namespace saccade SACCADE_EXPORT {

// The window of each level in input pixels. Window sides shrink geometrically from the image's
// to `size` (side_k = side·(size/side)^(k/(levels−1)), rounded); each window is centred on
// `centre` and shifted to lie inside the image. Cell (i, j) of a level covers the window's
// columns x + ⌊i·w/size⌋ … x + ⌊(i+1)·w/size⌋ − 1, and likewise for rows.
std::vector<cv::Rect> fovea_windows(cv::Size input, cv::Point2f centre, const GoncalvesConfig& config);
// Cell i of a window along one side: its first pixel (i = size gives the end).
int cell_start(int window_start, int window_side, int size, int i);
// The cell i of a window along one side that holds `pixel` (from the window's start, in
// [0, side)): ⌊i·side/size⌋ <= pixel < ⌊(i+1)·side/size⌋.
int cell_index(int pixel, int side, int size);
// The pixels of cell (i, j) of a window.
cv::Rect cell_rect(const cv::Rect& window, int size, cv::Point cell);
// The cell of level `coarser` (<= level; the windows nest) that holds the centre of cell (i, j)
// of level k; with coarser = 0, the region of the image.
cv::Point cell_holding(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell, int coarser);
cv::Point region_of(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell);
// The centre of cell (i, j) of level k in input pixels.
cv::Point2f cell_centre(const std::vector<cv::Rect>& windows, int size, int level, cv::Point cell);

// What the caller gives the goncalves model with each frame.
struct FoveaInputs {
    std::optional<cv::Point2f> centre;  // fovea centre in input pixels; default the image centre
    // Region maps, size × size CV_32F over the whole image (the cells of level 0), values in
    // [0, 1]; each fovea cell takes the value of the region that holds its centre. Empty: the
    // defaults T = 1 (nothing visited), E = 1 (everything of interest), H = 0 (no contact).
    cv::Mat T;  // visited: 1 where a region has not been visited, 0 where it has (inhibition of return)
    cv::Mat E;  // interest
    cv::Mat H;  // haptic: a binary map, 1 where a contact sensor reports a touch
    // Low-level weights (Sec. 5: "weights for each position in each attentional map"): per region,
    // a factor on its terms of the scene's features, w_D·D + w_I0·I^(0) + … + w_M·M, as a top-down
    // search sets them by the likelihood that its model appears there. Default 1.
    cv::Mat W;
    std::optional<TaskWeights> weights;  // w of S; default the profile of config.goncalves.profile
    // The right camera's image of a rectified stereo pair whose left image is the frame (a point
    // at column x of the frame is at x − d in it, d >= 0): the same size and type as the frame.
    // Empty: no stereo, D = 0.
    cv::Mat right;
};

// What one frame of saccade::FoveaPipeline (the goncalves model) produces. The buffers are owned
// by the pipeline and overwritten by the next frame: clone what you keep.
struct FoveaMaps {
    cv::Point2f centre;
    std::vector<cv::Rect> windows;  // per level, input pixels
    cv::Mat F;   // intensity I = (r+g+b)/3 averaged over each cell, in [0, 1]
    cv::Mat difference;  // ΔF = F − F of the previous frame; 0 on a first frame and after the fovea moved
    cv::Mat I0, I1, I2;  // I^(k) = (G_x^(k))² + (G_y^(k))², k = 0, 1, 2
    cv::Mat M;   // motion: (G_x^(1) * ΔF)² + (G_y^(1) * ΔF)²
    // Stereo disparity: the cascade's shift per cell as a share of the largest sought,
    // d·(window width of the level) / (disparity_range·image width), in [0, 1]; 0 without a right image.
    cv::Mat D;
    cv::Mat I2_right;  // I^(2) of the right image over the same windows; empty without one
    cv::Mat P, T, E, H, W;  // proximity 1 − distance/max distance to the fovea centre; the region maps per cell
    // Saliency, eq. 7 with the low-level weights: W·(w_D·D + Σ w·I^(k) + w_M·M) + w_E·E + w_P·P +
    // w_T·T + w_H·H, with I^(k) and M divided by their maxima over the fovea, the rest as they are.
    cv::Mat S;
    int size = 0;
    cv::Size input_size;  // the frame these maps come from
    long frame_index = 0;  // counts from 0 since construction or reset()
    // Per-pass times in pass-table order (fovea, gaussian_derivatives, disparity, fovea_saliency):
    // always on the CPU backend; on the Vulkan backend on a device with timestamps only.
    std::vector<PassTime> pass_times;
    bool empty() const { return S.empty(); }
    cv::Mat level(const cv::Mat& map, int k) const { return map.rowRange(k * size, (k + 1) * size); }
};

}  // namespace saccade
