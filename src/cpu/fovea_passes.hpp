// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The CPU reference of the goncalves model's passes (src/pass_table.hpp): fovea,
// gaussian_derivatives, disparity, saliency. Maps are fovea stacks (saccade/fovea.hpp): levels·size rows of
// size columns, written into caller-owned cv::Mats that are reused.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "model/derivative_kernels.hpp"
#include "saccade/config.hpp"

namespace saccade::cpu {

// fovea: F(cell) = the mean of I = (r+g+b)/3 (8-bit units / 255) over the cell's pixels. The
// 8-bit sums are exact integers, divided once, as the shader does.
void fovea(const cv::Mat& bgr, const std::vector<cv::Rect>& windows, int size, cv::Mat& F);


enum class Axis { x, y };
// G_d^(k) of one level: order k along d, the Gaussian (order 0) across it; border reflect-101.
void gaussian_derivative(const cv::Mat& level, const model::DerivativeKernels& kernels, int order, Axis d, cv::Mat& out);

// (G_x^(k) * src)² + (G_y^(k) * src)² of every level of a fovea stack: one map of
// gaussian_derivatives, as for the right image's I^(2).
void magnitudes(const cv::Mat& stack, int size, const model::DerivativeKernels& kernels, int order, cv::Mat& out, std::array<cv::Mat, 2>& scratch);

// gaussian_derivatives: per level, I^(k) = (G_x^(k) * F)² + (G_y^(k) * F)², k = 0, 1, 2, and
// M = (G_x^(1) * ΔF)² + (G_y^(1) * ΔF)².
struct DerivativeMaps {
    cv::Mat I0, I1, I2, M;
};
void gaussian_derivatives(const cv::Mat& F, const cv::Mat& difference, int size, const model::DerivativeKernels& kernels, DerivativeMaps& out,
                          std::array<cv::Mat, 2>& scratch);

// disparity: Gonçalves' D_a, "a simple cascade correlation approach over the second order
// Gaussian intensity I^(2)", level 0 first (docs/model-goncalves.md gives the rules). For each
// cell, the horizontal shift d (cells of its level) whose patch of I2_right, d cells to the left,
// best matches the cell's patch of I2 (least sum of squared differences); level 0 tries
// 0 … disparity_range, every finer level the coarser estimate ± one coarser cell. `shift` keeps d
// (CV_32S), D = d·(level window width) / (disparity_range·image width).
void disparity(const cv::Mat& I2, const cv::Mat& I2_right, const std::vector<cv::Rect>& windows, const GoncalvesConfig& config,
               cv::Mat& shift, cv::Mat& D);

// saliency, Gonçalves eq. 7: S = W·(Σ w·map over I^(0), I^(1), I^(2), M (each divided by its
// maximum over the whole fovea, so in [0, 1]; a map whose maximum is 0 adds 0), then w_D·D) +
// w·map over E, P, T, H as they are; W is the low-level weight of each cell (Sec. 5), on the
// terms of the scene's features. Summed in this order, float.
void fovea_saliency(const DerivativeMaps& features, const cv::Mat& D, const cv::Mat& E, const cv::Mat& P, const cv::Mat& T,
              const cv::Mat& H, const cv::Mat& W, const TaskWeights& w, cv::Mat& S);

}  // namespace saccade::cpu
