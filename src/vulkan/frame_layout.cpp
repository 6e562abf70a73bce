#include "vulkan/frame_layout.hpp"

#include <limits>
#include <string>

#include "cpu/passes.hpp"
#include "saccade/error.hpp"

namespace saccade::vulkan {

FrameLayout::FrameLayout(const Config& config, cv::Size input)
    : pairs(center_surround_pairs(config.feature_maps)),
      orientations(config.gabor.orientations),
      map_level(config.feature_maps.map_level),
      first_gabor_level(config.feature_maps.centers.front()),
      feature_count(static_cast<int>(pairs.size()) * (3 + config.gabor.orientations)) {
    sizes.push_back(input);
    for (int l = 1; l < config.levels(); ++l) sizes.push_back(cpu::pyr_down_size(sizes.back()));
    // Counted in 64 bits: a frame whose planes need more words than 32-bit offsets reach is refused
    // here, before a wrapped total could allocate a buffer smaller than the passes write. Every
    // plane starts on a whole vec4 (shaders/common.glsl reads and writes vec4s there).
    uint64_t next = header_words;
    const auto take = [&next, input](uint64_t words) {
        const uint64_t at = next;
        next += (words + 3) / 4 * 4;
        if (next > std::numeric_limits<uint32_t>::max())
            throw Error("a " + std::to_string(input.width) + "×" + std::to_string(input.height) +
                        " frame needs more than 2^32 words of device memory for its planes");
        return static_cast<uint32_t>(at);
    };
    feature_table = take(entry_words * feature_count);
    orientation_groups = (orientations + 3) / 4;
    gabor_taps = take(gabor_tap_words * orientation_groups * (config.gabor.size / 2 + 1));
    // Whole quads of pixels (shaders/frame.glsl).
    frame = take(3 * ((static_cast<uint64_t>(input.width) * static_cast<uint64_t>(input.height) + 3) / 4));
    upload_end = next;

    const int levels = static_cast<int>(sizes.size());
    for (int l = 0; l < levels; ++l) pyramid.push_back(take(4 * plane_words(l)));
    gabor_rows.assign(levels, 0);
    gabor.assign(levels, 0);
    for (int l = first_gabor_level; l < levels; ++l) {
        gabor_rows[l] = take((8 * orientation_groups + 1) * plane_words(l));
        gabor[l] = take(4 * orientation_groups * plane_words(l));
    }
    const uint32_t map_words = plane_words(map_level);
    orientation_sums = take(orientations * map_words);
    saliency_scratch = take(3 * map_words);
    n_previous = take(map_words);
    alpha = take(map_words);
    beta = take(map_words);

    download_begin = next;
    conspicuity = take(3 * map_words);
    saliency = take(map_words);
    surprise = take(map_words);
    maps_end = next;
    for (int k = 0; k < feature_count; ++k) features.push_back(take(plane_words(pairs[k % pairs.size()].center)));
    total = static_cast<uint32_t>(next);
}

}  // namespace saccade::vulkan
