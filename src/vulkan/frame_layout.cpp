// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/frame_layout.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "model/map_kernels.hpp"
#include "frame_surround.hpp"
#include "saccade/error.hpp"

namespace saccade::vulkan {

namespace {

uint64_t whole_vec4s(uint64_t words) { return (words + 3) / 4 * 4; }

}  // namespace

FrameLayout::FrameLayout(const Config& config_of_any_size, cv::Size input, PlaneReuse reuse)
    : config(config_of_any_size.for_frame(input.width, input.height)),
      pairs(center_surround_pairs(config.feature_maps)),
      orientations(config.gabor.orientations),
      map_level(config.feature_maps.map_level),
      first_gabor_level(config.feature_maps.centers.front()),
      feature_count(static_cast<int>(pairs.size()) * feature_channels(config.gabor.orientations)) {
    frame_size = input;
    surround_level = saccade::surround_level(config.feature_maps);
    surround_width = saccade::surround_width(surround_level);
    const cv::Size with_surround = input + cv::Size(2 * surround_width, 2 * surround_width);
    sizes = level_sizes(with_surround, config.levels()).pyramid;
    map_sizes = level_sizes(with_surround, config.levels()).maps;
    // Counted in 64 bits: a frame whose planes need more words than 32-bit offsets reach is refused
    // here, before a wrapped total could allocate a buffer smaller than the passes write. Every
    // plane starts on a whole vec4 (shaders/common.glsl reads and writes vec4s there).
    uint64_t next = header_words;
    const auto take = [&next, input](uint64_t words) {
        const uint64_t at = next;
        next += whole_vec4s(words);
        if (next > std::numeric_limits<uint32_t>::max())
            throw Error("a " + std::to_string(input.width) + "×" + std::to_string(input.height) +
                        " frame needs more than 2^32 words of device memory for its planes");
        return static_cast<uint32_t>(at);
    };
    feature_table = take(entry_words * feature_count);
    orientation_groups = (orientations + 3) / 4;
    gabor_taps = take(gabor_tap_words * orientation_groups * (config.gabor.size / 2 + 1));
    const cv::Size map = map_size();
    if (config.normalize.method == NormalizeMethod::iterative) {
        excitation_reach = static_cast<int>(model::iterative_kernel(map, config.normalize.sigma_ex).size()) - 1;
        inhibition_reach = static_cast<int>(model::iterative_kernel(map, config.normalize.sigma_inh).size()) - 1;
        iterative_block = take(iterative_block_words);
        excitation_taps = take(excitation_reach + 1);
        inhibition_taps = take(inhibition_reach + 1);
    }
    blur_reach = static_cast<int>(model::saliency_blur_kernel(map, config.saliency.blur).size()) - 1;
    if (blur_reach >= 0) blur_taps = take(blur_reach + 1);
    // A word per pixel (shaders/frame.glsl).
    frame = take(words(with_surround));
    upload_end = next;

    const uint32_t map_plane = map_words(map_level);
    n_previous = take(map_plane);
    alpha = take(map_plane);
    beta = take(map_plane);

    // The Gabor and centre-surround passes read the levels from first_gabor_level on; a level
    // before it is read only to make the next one. So level 0 is on the device only where a
    // centre is at level 0 (channels_pyr_down otherwise makes level 1 straight from the frame),
    // and the level just before first_gabor_level, live with it while pyr_down makes it, is dead
    // after that: it comes last, and every plane written later starts where it starts.
    const int count = static_cast<int>(sizes.size());
    level0_on_device = first_gabor_level == 0;
    pyramid.assign(count, 0);
    const int reused = reuse == PlaneReuse::dead_planes && first_gabor_level >= 2 ? first_gabor_level - 1 : -1;
    for (int l = level0_on_device ? 0 : 1; l <= first_gabor_level; ++l)
        if (l != reused) pyramid[l] = take(4 * plane_words(l));
    uint64_t reused_end = 0;
    if (reused > 0) {
        pyramid[reused] = take(4 * plane_words(reused));
        reused_end = next;
        next = pyramid[reused];
    }
    for (int l = first_gabor_level + 1; l < count; ++l) pyramid[l] = take(4 * plane_words(l));
    gabor_rows.assign(count, 0);
    gabor.assign(count, 0);
    for (int l = first_gabor_level; l < count; ++l) {
        gabor_rows[l] = take((8 * orientation_groups + 1) * plane_words(l));
        gabor[l] = take(4 * orientation_groups * plane_words(l));
    }
    for (int k = 0; k < feature_count; ++k) {
        const int c = pairs[k % pairs.size()].center;
        chains.push_back(static_cast<uint32_t>(next));
        for (int l = std::min(c + 1, map_level); l <= map_level; ++l) take(map_words(l));
    }
    orientation_sums = take(orientations * map_plane);
    saliency_scratch = take(3 * map_plane);
    if (config.normalize.method == NormalizeMethod::iterative) iterative_scratch = take(2 * feature_count * whole_vec4s(map_plane));

    download_begin = next;
    conspicuity = take(3 * map_plane);
    saliency = take(map_plane);
    surprise = take(map_plane);
    maps_end = next;
    // Channel by channel, the pairs' maps in the same order each time: a pair's maps are evenly
    // spaced, and center_surround addresses them without reading the feature table.
    for (int k = 0; k < feature_count; ++k) features.push_back(take(map_words(pairs[k % pairs.size()].center)));
    feature_stride = features[pairs.size()] - features[0];
    features_end = static_cast<uint32_t>(next);
    total = static_cast<uint32_t>(std::max(next, reused_end));
}

cv::Rect FrameLayout::inside(int level) const { return inside_frame(frame_size, surround_width, level); }

uint32_t FrameLayout::chain_plane(int k, int level) const {
    const int c = pairs[k % pairs.size()].center;
    uint64_t at = chains[k];
    for (int l = std::min(c + 1, map_level); l < level; ++l) at += whole_vec4s(map_words(l));
    return static_cast<uint32_t>(at);
}

}  // namespace saccade::vulkan
