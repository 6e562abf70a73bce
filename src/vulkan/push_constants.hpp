// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The push-constant blocks of the shaders, member for member. Push constants use the std430
// layout: a uvec2 is aligned to 8 bytes, a vec3 to 16; the alignas and static_asserts keep the
// C++ structs on the same offsets.
#include <array>
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#include "saccade_layout.h"  // the constants the shaders share

namespace saccade::vulkan {

struct NormalizeParams {  // shaders/normalize.glsl
    float ceiling, local_max_threshold, flat_range;
    uint32_t iterative;  // FrameLayout::iterative_block, 0 for the maxima method
};
static_assert(sizeof(NormalizeParams) == 16);

struct ChannelsMaxParams {  // shaders/channels_max.comp
    uint32_t frame, pixels;
};
static_assert(sizeof(ChannelsMaxParams) == 8);

struct ChannelsParams {  // shaders/channels.comp
    uint32_t frame, out_plane, pixels;
    float intensity_threshold;
};
static_assert(offsetof(ChannelsParams, intensity_threshold) == 12);

struct PyrDownParams {  // shaders/pyr_down.comp
    uint32_t src, dst;
    alignas(8) glm::uvec2 src_size;
    alignas(8) glm::uvec2 dst_size;
};
static_assert(offsetof(PyrDownParams, src_size) == 8 && offsetof(PyrDownParams, dst_size) == 16);

struct ChannelsPyrDownParams {  // shaders/channels_pyr_down.comp
    uint32_t frame, dst;
    alignas(8) glm::uvec2 src_size;
    alignas(8) glm::uvec2 dst_size;
    float intensity_threshold;
};
static_assert(offsetof(ChannelsPyrDownParams, dst_size) == 16 && offsetof(ChannelsPyrDownParams, intensity_threshold) == 24);

inline constexpr uint32_t gabor_levels_per_dispatch = SACCADE_GABOR_LEVELS_PER_DISPATCH;
inline constexpr uint32_t gabor_run = SACCADE_GABOR_RUN;  // outputs per invocation along the filter's axis
inline constexpr uint32_t center_surround_run = SACCADE_CENTER_SURROUND_RUN;  // pixels per invocation along the rows
inline constexpr uint32_t across_scale_sum_run = SACCADE_ACROSS_SCALE_SUM_RUN;  // pixels per invocation along the rows
inline constexpr uint32_t pyr_down_block_width = SACCADE_PYR_DOWN_BLOCK_WIDTH;
// The block heights of the three kernels that include shaders/pyr_down.glsl.
inline constexpr uint32_t pyr_down_block_height = SACCADE_PYR_DOWN_BLOCK_HEIGHT,
                          channels_pyr_down_block_height = SACCADE_CHANNELS_PYR_DOWN_BLOCK_HEIGHT,
                          reduce_maps_block_height = SACCADE_REDUCE_MAPS_BLOCK_HEIGHT;

struct GaborParams {  // shaders/gabor.glsl: both stages of gabor, for up to gabor_levels_per_dispatch levels
    uint32_t taps;
    int32_t radius;
    uint32_t groups, levels;
    std::array<uint32_t, gabor_levels_per_dispatch> src, dst, width, height;
};
static_assert(offsetof(GaborParams, src) == 16 && offsetof(GaborParams, height) == 16 + 3 * 4 * gabor_levels_per_dispatch &&
              sizeof(GaborParams) <= 128);  // 128 bytes: the least maxPushConstantsSize that Vulkan allows

struct CenterSurroundParams {  // shaders/center_surround.comp
    uint32_t center_colour, surround_colour, center_orientation, surround_orientation;
    alignas(8) glm::uvec2 center_size;
    alignas(8) glm::uvec2 surround_size;
    alignas(8) glm::uvec2 map_size;
    float scale;
    uint32_t first_map, feature_stride, orientations;
};
static_assert(offsetof(CenterSurroundParams, center_size) == 16 && offsetof(CenterSurroundParams, surround_size) == 24 &&
              offsetof(CenterSurroundParams, map_size) == 32 && offsetof(CenterSurroundParams, scale) == 40 &&
              offsetof(CenterSurroundParams, orientations) == 52);

struct ReduceMapsParams {  // shaders/reduce_maps.comp
    uint32_t feature_table;
    int32_t step, map_level;
    uint32_t pairs;
    alignas(8) glm::uvec2 frame;
    uint32_t pairs_at_step, channels;
};
static_assert(offsetof(ReduceMapsParams, frame) == 16 && sizeof(ReduceMapsParams) == 32);

struct NormalizeMapsParams {  // shaders/normalize.comp
    uint32_t feature_table;
    NormalizeParams normalize;
    int32_t map_level;
    alignas(8) glm::uvec2 frame;
    uint32_t scratch;
};
static_assert(offsetof(NormalizeMapsParams, normalize) == 4 && offsetof(NormalizeMapsParams, map_level) == 20 &&
              offsetof(NormalizeMapsParams, frame) == 24 && offsetof(NormalizeMapsParams, scratch) == 32);

struct AcrossScaleSumParams {  // shaders/across_scale_sum.comp
    uint32_t feature_table, pairs;
    int32_t map_level;
    alignas(8) glm::uvec2 size;
    uint32_t conspicuity, orientation_sums;
    alignas(8) glm::uvec2 frame;
};
static_assert(offsetof(AcrossScaleSumParams, size) == 16 && offsetof(AcrossScaleSumParams, orientation_sums) == 28 &&
              offsetof(AcrossScaleSumParams, frame) == 32);

struct AcrossScaleSumOrientationParams {  // shaders/across_scale_sum_orientation.comp
    uint32_t orientation_sums, orientations, out_plane;
    alignas(8) glm::uvec2 size;
    NormalizeParams normalize;
    uint32_t scratch;
};
static_assert(offsetof(AcrossScaleSumOrientationParams, size) == 16 &&
              offsetof(AcrossScaleSumOrientationParams, normalize) == 24 && offsetof(AcrossScaleSumOrientationParams, scratch) == 40);

struct SaliencyParams {  // shaders/saliency.comp
    uint32_t conspicuity, scratch, out_plane;
    alignas(8) glm::uvec2 size;
    NormalizeParams normalize;
    alignas(16) glm::vec3 weights;  // w_f / Σ w_f
    uint32_t blur_taps;
    int32_t blur_reach;
    uint32_t iterative_scratch;
};
static_assert(offsetof(SaliencyParams, size) == 16 && offsetof(SaliencyParams, normalize) == 24 &&
              offsetof(SaliencyParams, weights) == 48 && offsetof(SaliencyParams, blur_taps) == 60 &&
              offsetof(SaliencyParams, iterative_scratch) == 68);

struct SurpriseParams {  // shaders/surprise.comp
    uint32_t saliency, out_plane, n_previous, alpha, beta, pixels;
    float A, B, xi;
    uint32_t as_printed, accumulate;
};
static_assert(offsetof(SurpriseParams, A) == 24 && offsetof(SurpriseParams, accumulate) == 40);

struct FoveaParams {  // shaders/fovea.comp
    uint32_t frame, width, windows, size, levels, F, difference, previous, primed;
};
static_assert(sizeof(FoveaParams) == 36);

struct GaussianDerivativesParams {  // shaders/gaussian_derivatives.comp
    uint32_t F, difference, out_maps, taps;
    int32_t radius;
    uint32_t size, levels;
};
static_assert(sizeof(GaussianDerivativesParams) == 28);

struct DisparityParams {  // shaders/disparity.comp
    uint32_t I2, I2_right, windows, shift, out_plane, size, levels;
    int32_t range, radius;
    uint32_t stereo;
};
static_assert(sizeof(DisparityParams) == 40);

struct FoveaSaliencyParams {  // shaders/fovea_saliency.comp
    uint32_t features, D, maps, out_plane, cells, weights;
};
static_assert(sizeof(FoveaSaliencyParams) == 24);

struct SpecialFunctionsProbeParams {  // shaders/special_functions_probe.comp
    uint32_t points, results, count;
};
static_assert(sizeof(SpecialFunctionsProbeParams) == 12);

}  // namespace saccade::vulkan
