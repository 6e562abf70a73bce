// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where every plane of a frame lives in the arena, in 32-bit words: computed once per frame size.
// The order groups what crosses to the host: first what is uploaded every frame (the header, the
// feature table, the Gabor taps, the BGRX frame), last what is downloaded (Ī, C̄, Ō, S, LS,
// then the raw feature maps, downloaded only with keep_features). Pyramid levels that no centre
// or surround is at are only there to make the next level: level 0, the largest, is not on the
// device at all unless a centre is at level 0, and the planes written after the first centre
// level is made lie over the level before it (PlaneReuse::dead_planes). For 1920×1080 with the
// default configuration that is 28.6 MiB; it was 66 with every level and no reuse.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "model/feature_maps.hpp"
#include "saccade_layout.h"
#include "saccade/config.hpp"

namespace saccade::vulkan {

// The constants the shaders share (shaders/saccade_layout.h).
inline constexpr uint32_t max_sum_word = SACCADE_MAX_SUM_WORD, primed_word = SACCADE_PRIMED_WORD;
inline constexpr uint32_t header_words = 16;  // a multiple of 4
inline constexpr uint32_t entry_words = SACCADE_ENTRY_WORDS;  // whole vec4s: across_scale_sum reads an entry as two
// raw: the feature map at its centre level, of width × height; chain: its planes at the levels
// from c + 1 to the map level (c below it), or at the map level (c at or above it), each on a
// whole vec4 after the one before: the last is the map at the map level. The normalize pass
// writes the map's N(·) = ((v − lo)·scale)·factor into lo, scale, factor (1, 1, 0 → the
// identity (0, 1, 1) where the iterative N(·) changed the map itself).
enum EntryField : uint32_t {
    entry_raw = SACCADE_ENTRY_RAW, entry_width = SACCADE_ENTRY_WIDTH, entry_height = SACCADE_ENTRY_HEIGHT,
    entry_level = SACCADE_ENTRY_LEVEL, entry_lo = SACCADE_ENTRY_LO, entry_scale = SACCADE_ENTRY_SCALE,
    entry_factor = SACCADE_ENTRY_FACTOR, entry_chain = SACCADE_ENTRY_CHAIN
};
static_assert(entry_words % 4 == 0 && entry_lo == 4, "shaders/across_scale_sum.comp reads an entry as two vec4s");
// Per group of four θ and per tap offset j: row cos, row sin, column cos, column sin, column DC
// (a vec4 each, one θ per lane), then the envelope g(j) (shaders/gabor.glsl).
inline constexpr uint32_t gabor_tap_words = SACCADE_GABOR_TAP_WORDS;
// The iterative N(·)'s parameters (shaders/normalize.glsl's IterativeBlock).
inline constexpr uint32_t iterative_block_words = 8;
enum IterativeField : uint32_t {
    iterative_iterations, iterative_c_ex2, iterative_c_inh2, iterative_C_inh,
    iterative_excitation_reach, iterative_inhibition_reach, iterative_excitation_taps, iterative_inhibition_taps
};
enum GaborTap : uint32_t { tap_row_cos, tap_row_sin, tap_col_cos, tap_col_sin, tap_col_dc, tap_envelope };

// PlaneReuse::none keeps every plane of the last frame readable, for the conformance tests
// (src/pass_runner.hpp), which compare each pass's inputs and outputs after the whole frame.
enum class PlaneReuse { dead_planes, none };

struct FrameLayout {
    // Throws saccade::Error when the frame's planes need more than 2^32 words.
    FrameLayout(const Config& config, cv::Size input, PlaneReuse reuse = PlaneReuse::dead_planes);

    // 64 bits, as the layout is summed: every offset is below 2^32 once the constructor returns.
    uint64_t plane_words(int level) const { return words(sizes[level]); }      // a pyramid level's
    uint64_t map_words(int level) const { return words(map_sizes[level]); }    // a map's at the level
    cv::Size map_size() const { return map_sizes[map_level]; }
    // The frame's part of a map at `level`: its pixels past the surround.
    cv::Rect inside(int level) const;
    static uint64_t words(cv::Size size) { return static_cast<uint64_t>(size.width) * static_cast<uint64_t>(size.height); }
    // Feature map k's plane at `level` of its chain (EntryField): the chain's planes one after
    // the other on whole vec4s, as shaders/common.glsl's chain_plane finds them.
    uint32_t chain_plane(int k, int level) const;
    uint32_t at_map(int k) const { return chain_plane(k, map_level); }

    Config config;  // this frame size's (Config::for_frame)
    cv::Size frame_size;  // the input's; every plane is of it with its surround (src/frame_surround.hpp)
    int surround_level = 0, surround_width = 0;
    std::vector<CenterSurroundPair> pairs;
    int orientations = 0, map_level = 0, first_gabor_level = 0, feature_count = 0;
    std::vector<cv::Size> sizes;      // per pyramid level, covering the frame with its surround (model/feature_maps.hpp)
    std::vector<cv::Size> map_sizes;  // per level, its pixels inside the frame with its surround

    uint32_t feature_table = 0;  // entry_words per feature map
    int orientation_groups = 0;  // θ in fours: the Gabor pass works on vec4s
    uint32_t gabor_taps = 0;     // the separable taps, as shaders/gabor.glsl reads them
    // normalize.method iterative: the block its shaders read (shaders/normalize.glsl:
    // IterativeBlock), then the taps 0 … reach of its excitatory and inhibitory Gaussians at the
    // map level. The taps 0 … reach of S's blur (saliency.blur).
    uint32_t iterative_block = 0, excitation_taps = 0, inhibition_taps = 0, blur_taps = 0;
    int excitation_reach = 0, inhibition_reach = 0, blur_reach = -1;  // −1: no blur
    uint32_t frame = 0;          // BGRX8, a word per pixel: the frame with its surround
    uint32_t upload_end = 0;

    uint32_t n_previous = 0, alpha = 0, beta = 0;  // the surprise beliefs, kept from frame to frame
    bool level0_on_device = false;  // else pyramid[0] is not a plane: channels makes level 1
    std::vector<uint32_t> pyramid;  // per level: a plane of vec4s (I, RG, BY, 0)
    std::vector<uint32_t> gabor_rows;  // per level from first_gabor_level: shaders/gabor.glsl's planes
    std::vector<uint32_t> gabor;       // per level from first_gabor_level: a vec4 plane per group of four θ
    std::vector<uint32_t> chains;   // per feature map: its chain's first plane (EntryField)
    uint32_t orientation_sums = 0;  // one plane per θ at the map level
    uint32_t saliency_scratch = 0;  // three planes
    uint32_t iterative_scratch = 0;  // two planes per feature map at the map level (normalize.method iterative)

    uint32_t download_begin = 0;
    uint32_t conspicuity = 0;  // Ī, C̄, Ō
    uint32_t saliency = 0, surprise = 0;
    std::vector<uint32_t> features;  // raw feature maps, k = channel · pairs + pair
    uint32_t feature_stride = 0;     // words from a pair's map of one channel to its map of the next
    uint32_t maps_end = 0;           // the end of the download without the feature maps
    uint32_t features_end = 0;       // with them
    uint32_t total = 0;              // the arena's words: features_end, or level 0's end where that is later
};

}  // namespace saccade::vulkan
