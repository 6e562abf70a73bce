// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The layout constants that the shaders and the C++ side share, written once: included by
// shaders/common.glsl and by src/vulkan/frame_layout.hpp and push_constants.hpp. Only #defines,
// in the syntax that GLSL and C++ have in common.

// The header at the start of the arena.
#define SACCADE_MAX_SUM_WORD 0u  // max(r + g + b) over the frame, 8-bit units (atomicMax)
#define SACCADE_PRIMED_WORD 1u   // 1 when a previous frame's beliefs exist

// The feature table: 8 words per feature map, the normalize pass writing the map's N(·) into
// lo, scale and factor (src/vulkan/frame_layout.hpp says what each field holds).
#define SACCADE_ENTRY_WORDS 8u
#define SACCADE_ENTRY_RAW 0u
#define SACCADE_ENTRY_WIDTH 1u
#define SACCADE_ENTRY_HEIGHT 2u
#define SACCADE_ENTRY_LEVEL 3u
#define SACCADE_ENTRY_LO 4u
#define SACCADE_ENTRY_SCALE 5u
#define SACCADE_ENTRY_FACTOR 6u
#define SACCADE_ENTRY_CHAIN 7u

// The workgroup size of the kernels that reduce a whole map in one workgroup
// (shaders/normalize.glsl): a specialization constant, this its default (src/vulkan/kernels.cpp
// sets normalize's per device).
#define SACCADE_REDUCTION_GROUP_SIZE_ID 0
#define SACCADE_REDUCTION_GROUP_SIZE 64

// gabor: the levels one dispatch filters, the words of taps per offset j, and the outputs one
// invocation makes along the filter's axis (shaders/gabor.glsl).
#define SACCADE_GABOR_LEVELS_PER_DISPATCH 7u
#define SACCADE_GABOR_TAP_WORDS 24u
#define SACCADE_GABOR_RUN 4

// center_surround and across_scale_sum: the pixels one invocation makes along the row.
#define SACCADE_CENTER_SURROUND_RUN 4
#define SACCADE_ACROSS_SCALE_SUM_RUN 4

// pyr_down, channels_pyr_down and reduce_maps: an invocation's block of outputs
// (shaders/pyr_down.glsl), its height per kernel.
#define SACCADE_PYR_DOWN_BLOCK_WIDTH 4
#define SACCADE_PYR_DOWN_BLOCK_HEIGHT 32
#define SACCADE_CHANNELS_PYR_DOWN_BLOCK_HEIGHT 8
#define SACCADE_REDUCE_MAPS_BLOCK_HEIGHT 32
