#include "vulkan/frame_layout.hpp"

#include "cpu/passes.hpp"

namespace saccade::vulkan {

FrameLayout::FrameLayout(const Config& config, cv::Size input)
    : pairs(center_surround_pairs(config.feature_maps)),
      orientations(config.gabor.orientations),
      map_level(config.feature_maps.map_level),
      first_gabor_level(config.feature_maps.centers.front()),
      feature_count(static_cast<int>(pairs.size()) * (3 + config.gabor.orientations)) {
    sizes.push_back(input);
    for (int l = 1; l < config.levels(); ++l) sizes.push_back(cpu::pyr_down_size(sizes.back()));
    uint32_t next = header_words;
    // Every plane starts on a whole vec4 (shaders/common.glsl reads and writes vec4s there).
    const auto take = [&next](uint32_t words) {
        const uint32_t at = next;
        next += (words + 3) / 4 * 4;
        return at;
    };
    feature_table = take(entry_words * feature_count);
    orientation_groups = (orientations + 3) / 4;
    gabor_taps = take(gabor_tap_words * orientation_groups * (config.gabor.size / 2 + 1));
    frame = take(3 * ((static_cast<uint32_t>(input.area()) + 3) / 4));  // whole quads of pixels (shaders/frame.glsl)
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
    total = next;
}

}  // namespace saccade::vulkan
