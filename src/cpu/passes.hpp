#pragma once
// The CPU reference backend: one function per pass of the pass table (src/pass_table.hpp), with
// the pass's name. Every output is written into a caller-owned cv::Mat that is reused when it
// already has the right size and type, so a steady stream of frames allocates nothing.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade::cpu {

// 1. channels: BGR8 → CV_32FC3 planes (I, RG, BY) at the input size. Values in units of the
// 8-bit range divided by 255, so I ∈ [0, 1].
void channels(const cv::Mat& bgr, const ChannelsConfig& config, cv::Mat& irgby);

// 2. pyr_down: [1 4 6 4 1]/16 separable blur, border reflect-101, then 2× decimation to
// floor(width/2) × floor(height/2). Any number of float channels.
void pyr_down(const cv::Mat& src, cv::Mat& dst);
cv::Size pyr_down_size(cv::Size size);

// 3. gabor: orientation energy sqrt(even² + odd²) of a quadrature Gabor pair at angle θ on one
// intensity level. The kernels are made once by make_gabor_kernels.
struct GaborKernels {
    std::vector<cv::Mat> even, odd;  // one CV_32F kernel pair per orientation
    // The same pairs in separable form, which gabor() filters with (equal up to float rounding):
    // even + i·odd = [v(y)·u(x) − c_θ·g(y)·g(x)] / Σ envelope, with g the 1-D Gaussian,
    // u(x) = g(x)·exp(i·k·cos θ·x), v(y) = g(y)·exp(i·k·sin θ·y) and c_θ the DC correction.
    // Taps for the offsets 0 … size/2: the cosine parts and g are even in the offset, the sine
    // parts odd. The column taps carry the 1 / Σ envelope.
    struct Separable {
        std::vector<float> row_cos, row_sin, col_cos, col_sin, col_dc;
    };
    std::vector<Separable> separable;  // one per orientation
    std::vector<float> envelope;       // g: the row taps of the DC term
};
GaborKernels make_gabor_kernels(const GaborConfig& config);
void gabor(const cv::Mat& intensity, const GaborKernels& kernels, int theta, cv::Mat& energy, cv::Mat& scratch);

// Bilinear interpolation between pyramid levels: pixel x of the destination samples the source
// at x·2^−levels_up (border replicated), since pyr_down keeps the even samples; levels_up =
// source level − destination level, negative when going down. Mapping by the dyadic factor,
// not by the ratio of the sizes with a half-pixel shift (as cv::resize does), keeps every
// level aligned with the frame, also where floor halving leaves a level a little short.
void interpolate_level(const cv::Mat& src, int levels_up, cv::Size size, cv::Mat& dst);

// 4. center_surround: |F(c) − F(s)↑| with F(s) bilinearly interpolated from level s to level c.
// Works per channel on multi-channel maps; `scratch` holds the interpolated surround.
void center_surround(const cv::Mat& center, const cv::Mat& surround, int levels_up, cv::Mat& out, cv::Mat& scratch);

// 5. normalize: N(·). Scale to [0, M]; m̄ = mean of the local maxima (≥ their 8 neighbours and
// ≥ local_max_threshold · M) other than the global one; multiply by (M − m̄)². A flat map
// (max − min < flat_range: float rounding, not a feature) becomes 0. In place is allowed.
void normalize(const cv::Mat& src, const NormalizeConfig& config, cv::Mat& dst);

// 6. across_scale_sum: ⊕, each map interpolated from its level to the map level and added
// point by point.
struct LevelMap {
    const cv::Mat* map;
    int level;
};
void across_scale_sum(const std::vector<LevelMap>& maps, int map_level, cv::Size size, cv::Mat& sum, cv::Mat& scratch);

// 7. saliency: S = Σ w_f N(F̄_f) / Σ w_f over the three conspicuity maps.
void saliency(const std::array<cv::Mat, 3>& conspicuity, const WeightsConfig& weights,
              const NormalizeConfig& config, cv::Mat& S, cv::Mat& scratch);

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
