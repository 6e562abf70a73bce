// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The CPU reference backend: one function per pass of the pass table (src/pass_table.hpp), with
// the pass's name. Every output is written into a caller-owned cv::Mat that is reused when it
// already has the right size and type, so a steady stream of frames allocates nothing.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "model/feature_maps.hpp"
#include "model/gabor_kernels.hpp"
#include "saccade/config.hpp"

namespace saccade::cpu {

// 1. channels: BGR8 → CV_32FC3 planes (I, RG, BY) at the input size. Values in units of the
// 8-bit range divided by 255, so I ∈ [0, 1].
void channels(const cv::Mat& bgr, const ChannelsConfig& config, cv::Mat& irgby);

// 2. pyr_down: [1 4 6 4 1]/16 separable blur, border reflect-101, then 2× decimation to `size`
// (the level below: model/feature_maps.hpp's pyramid_level_below or map_level_below). Any number of
// float channels.
void pyr_down(const cv::Mat& src, cv::Size size, cv::Mat& dst);

// 3. gabor: orientation energy sqrt(even² + odd²) of a quadrature Gabor pair at angle θ on one
// intensity level. The kernels are made once by model::make_gabor_kernels.
void gabor(const cv::Mat& intensity, const model::GaborKernels& kernels, int theta, cv::Mat& energy, cv::Mat& scratch);

// Bilinear interpolation between pyramid levels: pixel x of the destination samples the source
// at x·2^−levels_up (border replicated), since pyr_down keeps the even samples; levels_up =
// source level − destination level, negative when going down. Mapping by the dyadic factor,
// not by the ratio of the sizes with a half-pixel shift (as cv::resize does), keeps every
// level aligned with the frame, also where floor halving leaves a level a little short.
void interpolate_level(const cv::Mat& src, int levels_up, cv::Size size, cv::Mat& dst);

// 4. center_surround: the difference F(c) − F(s)↑ over `size` (the centre level's maps, the
// part of `center` inside the frame), F(s) bilinearly interpolated from level s to level c,
// channel by channel (multi-channel maps); `scratch` holds the interpolated surround.
void center_surround(const cv::Mat& center, const cv::Mat& surround, int levels_up, cv::Size size, cv::Mat& difference,
                     cv::Mat& scratch);
// A feature map from one channel of that difference, by its contrast (model/feature_maps.hpp).
void contrast(const cv::Mat& difference, int channel, Contrast contrast, cv::Mat& feature);
// Also pass 4: a feature map at its level brought to the map level, where ⊕ adds it and the
// iterative N(·) works on it: pyr_down level by level from a finer level (so that a small
// object's conspicuity does not depend on where it falls on the coarser grid), bilinear
// interpolation from a coarser one. `map_sizes`: the maps' size at every level.
void to_map_level(const cv::Mat& map, int level, int map_level, const std::vector<cv::Size>& map_sizes, cv::Mat& out,
                  cv::Mat& scratch);

// 5. normalize: N(·) of a feature map into `dst`, applied to `map` (the map at the map level).
// maxima: scale to [0, ceiling]; m̄ = mean of the local maxima (≥ their 8 neighbours and ≥
// local_max_threshold · M) other than the global one; multiply by (M − m̄)². Measured on
// `measured` (the map at its own level; `map` itself where that is the map level) and applied to
// `map` as the affine ((v − lo)·scale)·factor. A flat map (max − min < flat_range: float
// rounding, not a feature) becomes 0.
// iterative: `map` scaled to [0, ceiling] and then, `iterations` times, M ← max(M + c_ex²·G_ex ∗ M −
// c_inh²·G_inh ∗ M − C_inh·max(M), 0) (normalize_iterative.cpp); `measured` is not used.
// In place (dst the same as map) is allowed.
void normalize(const cv::Mat& measured, const cv::Mat& map, const NormalizeConfig& config, cv::Mat& dst);
// N(·) of a map as the maxima method applies it: ((v − lo)·scale)·factor; all 0 for a flat map.
struct Normalisation {
    float lo = 0, scale = 0, factor = 0;
};
Normalisation maxima_normalisation(const cv::Mat& measured, const NormalizeConfig& config);
void normalize_iterative(cv::Mat& map, const NormalizeConfig& config);

// 6. across_scale_sum: ⊕, the normalised maps (all at the map level) added point by point.
void across_scale_sum(const std::vector<const cv::Mat*>& maps, cv::Mat& sum);

// 7. saliency: S = G ∗ (Σ w_f N(F̄_f) / Σ w_f) over the three conspicuity maps, G a Gaussian of
// σ = blur × the map's width (none for 0), reflect-101.
void saliency(const std::array<cv::Mat, 3>& conspicuity, const WeightsConfig& weights, const NormalizeConfig& config,
              float blur, cv::Mat& S, cv::Mat& scratch);

// 8. surprise: local surprise LS in bits (main paper, Sec. III-A). The beliefs of the previous
// frame live in SurpriseState; the first frame after a reset gives LS = 0.
struct SurpriseState {
    bool primed = false;  // a previous frame exists
    cv::Mat n;            // paper mode: N1D(λ) of the previous frame
    cv::Mat n_now;        // N1D(λ) of this frame
    cv::Mat alpha, beta;  // accumulate mode: the current belief per pixel
};
void surprise(const cv::Mat& S, const SurpriseConfig& config, SurpriseState& state, cv::Mat& LS);

}  // namespace saccade::cpu
