// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/vulkan_engine.hpp"

#include <algorithm>
#include <bit>

#include "model/gabor_kernels.hpp"
#include "model/map_kernels.hpp"
#include "vulkan/push_constants.hpp"

namespace saccade::vulkan {

namespace {

// Each dispatch's workgroups divide by the kernel's workgroup size, read from its SPIR-V
// (Recorder::local_size).
// channels_max: at most this many workgroups, as lavapipe pays for each one's reduction: its
// barriers switch between the group's SIMD batches.
constexpr uint32_t max_channels_max_groups = 16;

glm::uvec2 extent(cv::Size size) { return {static_cast<uint32_t>(size.width), static_cast<uint32_t>(size.height)}; }

// The workgroups of pyr_down, channels_pyr_down and reduce_maps, of this local size, for a level
// of this size.
glm::uvec2 pyr_down_grid(cv::Size size, const LocalSize& group) {
    return {groups(groups(static_cast<uint32_t>(size.width), pyr_down_block_width), group.x),
            groups(groups(static_cast<uint32_t>(size.height), pyr_down_block_height), group.y)};
}

NormalizeParams normalize_params(const NormalizeConfig& config, const FrameLayout& l) {
    return {config.ceiling, config.local_max_threshold, config.flat_range, l.iterative_block};
}

}  // namespace

// The kernels record() dispatches: the only ones this model's device compiles.
constexpr std::array itti_kernels{Kernel::channels,         Kernel::channels_max,  Kernel::channels_pyr_down,
                                  Kernel::pyr_down,         Kernel::gabor_rows,    Kernel::gabor_columns,
                                  Kernel::center_surround,  Kernel::normalize,     Kernel::reduce_maps,
                                  Kernel::across_scale_sum, Kernel::across_scale_sum_orientation,
                                  Kernel::saliency,         Kernel::surprise};

VulkanEngine::VulkanEngine(const Config& config, const PipelineOptions& options, PlaneReuse reuse)
    : config_(config), options_(options), reuse_(reuse), gpu_(shared_gpu(options.device)), timer_(gpu_->context) {
    gpu_->prepare(itti_kernels);
}

void VulkanEngine::reset() {
    primed_ = false;
    frame_index_ = 0;
}

void VulkanEngine::set_weights(const WeightsConfig& weights) {
    const WeightsConfig& w = config_.weights;
    if (weights.intensity == w.intensity && weights.color == w.color && weights.orientation == w.orientation) return;
    config_.weights = weights;
    if (recorder_) record();  // the previous submission has completed: process() waits for it
}

const Maps& VulkanEngine::process(const cv::Mat& bgr) {
    stage(bgr);
    recorder_->submit_and_wait();
    return collect();
}

void VulkanEngine::stage(const cv::Mat& bgr) {
    if (!layout_ || bgr.size() != maps_.input_size) allocate(bgr.size());
    upload(bgr);
}

const Maps& VulkanEngine::collect() {
    timer_.read(maps_.pass_times);
    primed_ = true;
    maps_.frame_index = frame_index_++;
    return maps_;
}

void VulkanEngine::upload(const cv::Mat& bgr) {
    uint32_t* host = arena_->host();
    host[max_sum_word] = 0;
    host[primed_word] = primed_ ? 1 : 0;
    arena_->write_bgrx8(layout_->frame, surround_.make(bgr, layout_->surround_level));
}

void VulkanEngine::allocate(cv::Size input) {
    recorder_.reset();
    arena_.reset();
    try {
        layout_ = std::make_unique<FrameLayout>(config_, input, reuse_);
        arena_ = std::make_unique<Arena>(gpu_->context, layout_->total);
        recorder_ = std::make_unique<Recorder>(*gpu_, *arena_);
        write_constants();
        record();
    } catch (...) {  // no half-made frame size: the next frame allocates again
        recorder_.reset();
        arena_.reset();
        layout_.reset();
        throw;
    }
    primed_ = false;
    frame_index_ = 0;
    const FrameLayout& l = *layout_;
    maps_ = {};
    maps_.input_size = input;
    maps_.map_level = l.map_level;
    // The frame's part of each map: the maps are of the frame with its surround.
    const cv::Rect inside = l.inside(l.map_level);
    for (int f = 0; f < feature_count; ++f) maps_.conspicuity[f] = plane(l.conspicuity + f * l.map_words(l.map_level), l.map_size())(inside);
    maps_.saliency = plane(l.saliency, l.map_size())(inside);
    maps_.surprise = plane(l.surprise, l.map_size())(inside);
    if (!options_.keep_features) return;
    const int pairs = static_cast<int>(l.pairs.size());
    for (int k = 0; k < l.feature_count; ++k) {
        const auto [c, s] = l.pairs[k % pairs];
        maps_.features.push_back({feature_map_name(k / pairs, l.orientations), c, s, plane(l.features[k], l.map_sizes[c])(l.inside(c))});
    }
}

cv::Mat VulkanEngine::plane(uint32_t offset, cv::Size size, int type) const {
    return cv::Mat(size, type, arena_->host_float(offset));
}

// What stays the same from frame to frame, uploaded with every frame where the arena is staged.
void VulkanEngine::write_constants() {
    const FrameLayout& l = *layout_;
    uint32_t* host = arena_->host();
    const int pairs = static_cast<int>(l.pairs.size());
    for (int k = 0; k < l.feature_count; ++k) {
        uint32_t* entry = host + l.feature_table + k * entry_words;
        const int level = l.pairs[k % pairs].center;
        std::fill_n(entry, entry_words, 0u);
        entry[entry_raw] = l.features[k];
        entry[entry_width] = static_cast<uint32_t>(l.map_sizes[level].width);
        entry[entry_height] = static_cast<uint32_t>(l.map_sizes[level].height);
        entry[entry_level] = static_cast<uint32_t>(level);
        entry[entry_chain] = l.chains[k];
    }
    const auto write_taps = [this](uint32_t offset, const std::vector<float>& taps) { std::ranges::copy(taps, arena_->host_float(offset)); };
    const NormalizeConfig& n = l.config.normalize;
    if (n.method == NormalizeMethod::iterative) {
        uint32_t* block = host + l.iterative_block;
        block[iterative_iterations] = static_cast<uint32_t>(n.iterations);
        const auto as_word = [](float v) { return std::bit_cast<uint32_t>(v); };
        block[iterative_c_ex2] = as_word(n.c_ex * n.c_ex);
        block[iterative_c_inh2] = as_word(n.c_inh * n.c_inh);
        block[iterative_C_inh] = as_word(n.C_inh);
        block[iterative_excitation_reach] = static_cast<uint32_t>(l.excitation_reach);
        block[iterative_inhibition_reach] = static_cast<uint32_t>(l.inhibition_reach);
        block[iterative_excitation_taps] = l.excitation_taps;
        block[iterative_inhibition_taps] = l.inhibition_taps;
        write_taps(l.excitation_taps, model::iterative_kernel(l.map_size(), n.sigma_ex));
        write_taps(l.inhibition_taps, model::iterative_kernel(l.map_size(), n.sigma_inh));
    }
    if (l.blur_reach >= 0) write_taps(l.blur_taps, model::saliency_blur_kernel(l.map_size(), l.config.saliency.blur));
    // The separable taps, θ in the vec4 lanes; orientations past the last get zero taps.
    const model::GaborKernels kernels = model::make_gabor_kernels(config_.gabor);
    const int radius = config_.gabor.size / 2;
    float* taps = arena_->host_float(l.gabor_taps);
    std::fill_n(taps, gabor_tap_words * l.orientation_groups * (radius + 1), 0.0f);
    for (int group = 0; group < l.orientation_groups; ++group)
        for (int j = 0; j <= radius; ++j) {
            float* at = taps + (group * (radius + 1) + j) * gabor_tap_words;
            at[4 * tap_envelope] = kernels.envelope[j];
            for (int lane = 0; lane < 4 && 4 * group + lane < l.orientations; ++lane) {
                const model::GaborKernels::Separable& s = kernels.separable[4 * group + lane];
                for (const auto& [field, values] : {std::pair{tap_row_cos, &s.row_cos}, {tap_row_sin, &s.row_sin},
                                                   {tap_col_cos, &s.col_cos}, {tap_col_sin, &s.col_sin}, {tap_col_dc, &s.col_dc}})
                    at[4 * field + lane] = (*values)[j];
            }
        }
}

void VulkanEngine::record() {
    const FrameLayout& l = *layout_;
    Recorder& r = *recorder_;
    const int levels = static_cast<int>(l.sizes.size());
    const cv::Size input = l.sizes[0];
    r.begin();
    arena_->record_upload(r.commands(), 0, l.upload_end);
    timer_.record_start(r.commands());

    // 1. channels: max(I), then the planes: level 0, or level 1 straight from the frame where no
    // centre is at level 0 (its time then includes that of pyr_down to level 1).
    const auto pixels = static_cast<uint32_t>(input.area());
    r.dispatch(Kernel::channels_max, ChannelsMaxParams{l.frame, pixels},
               std::min(groups(pixels, r.local_size(Kernel::channels_max).x), max_channels_max_groups));
    r.pass_barrier();
    const float threshold = config_.channels.intensity_threshold;
    if (l.level0_on_device) {
        r.dispatch(Kernel::channels, ChannelsParams{l.frame, l.pyramid[0], pixels, threshold},
                   groups(groups(pixels, 4), r.local_size(Kernel::channels).x));  // a quad of pixels per invocation
    } else {
        const cv::Size size = l.sizes[1];
        const glm::uvec2 grid = pyr_down_grid(size, r.local_size(Kernel::channels_pyr_down));
        r.dispatch(Kernel::channels_pyr_down, ChannelsPyrDownParams{l.frame, l.pyramid[1], extent(input), extent(size), threshold},
                   grid.x, grid.y);
    }
    r.pass_barrier();

    timer_.record_end_of(r.commands(), Pass::channels);

    // 2. pyr_down, level by level from the first that channels did not make.
    for (int level = l.level0_on_device ? 1 : 2; level < levels; ++level) {
        const cv::Size size = l.sizes[level];
        const glm::uvec2 grid = pyr_down_grid(size, r.local_size(Kernel::pyr_down));
        r.dispatch(Kernel::pyr_down, PyrDownParams{l.pyramid[level - 1], l.pyramid[level], extent(l.sizes[level - 1]), extent(size)},
                   grid.x, grid.y);
        r.pass_barrier();
    }

    timer_.record_end_of(r.commands(), Pass::pyr_down);

    // 3. gabor: along the rows of every level, then along the columns; θ in fours in z.
    const auto orientations = static_cast<uint32_t>(l.orientations);
    const auto theta_groups = static_cast<uint32_t>(l.orientation_groups);
    const int radius = config_.gabor.size / 2;
    // A workgroup's span of outputs: `gabor_run` along the direction of the filter per invocation.
    const auto gabor = [&](Kernel kernel, const std::vector<uint32_t>& src, const std::vector<uint32_t>& dst, glm::uvec2 run) {
        const LocalSize& group = r.local_size(kernel);
        const glm::uvec2 span(run.x * group.x, run.y * group.y);
        for (int first = l.first_gabor_level; first < levels; first += static_cast<int>(gabor_levels_per_dispatch)) {
            GaborParams params{l.gabor_taps, radius, theta_groups, 0, {}, {}, {}, {}};
            uint32_t tiles = 0;
            for (int level = first; level < std::min(levels, first + static_cast<int>(gabor_levels_per_dispatch)); ++level) {
                const cv::Size size = l.sizes[level];
                const uint32_t k = params.levels++;
                params.src[k] = src[level];
                params.dst[k] = dst[level];
                params.width[k] = static_cast<uint32_t>(size.width);
                params.height[k] = static_cast<uint32_t>(size.height);
                tiles += groups(params.width[k], span.x) * groups(params.height[k], span.y);
            }
            r.dispatch(kernel, params, tiles, 1, theta_groups);
        }
        r.pass_barrier();
    };
    gabor(Kernel::gabor_rows, l.pyramid, l.gabor_rows, {gabor_run, 1});
    gabor(Kernel::gabor_columns, l.gabor_rows, l.gabor, {1, gabor_run});

    timer_.record_end_of(r.commands(), Pass::gabor);

    // 4. center_surround: one dispatch per (c, s) pair, its maps four at a time in z.
    const auto pairs = static_cast<uint32_t>(l.pairs.size());
    for (uint32_t p = 0; p < pairs; ++p) {
        const auto [c, s] = l.pairs[p];
        const CenterSurroundParams params{l.pyramid[c], l.pyramid[s], l.gabor[c], l.gabor[s], extent(l.sizes[c]),
                                          extent(l.sizes[s]), extent(l.map_sizes[c]), std::ldexp(1.0f, c - s), l.features[p],
                                          l.feature_stride, orientations};
        const LocalSize& group = r.local_size(Kernel::center_surround);
        r.dispatch(Kernel::center_surround, params, groups(l.map_sizes[c].width, group.x), groups(l.map_sizes[c].height, group.y),
                   1 + theta_groups);
    }
    r.pass_barrier();
    // Every feature map to the map level: level by level down from the finest centre, four maps a
    // workgroup's lanes, then those at or above it copied or interpolated.
    const glm::uvec2 frame = extent(input);  // with its surround: every map is of it
    const auto features = static_cast<uint32_t>(l.feature_count);
    const auto channels = static_cast<uint32_t>(feature_channels(l.orientations));
    for (int step = l.first_gabor_level; step < l.map_level; ++step) {
        const auto at_step = static_cast<uint32_t>(std::ranges::count_if(l.pairs, [&](const auto& p) { return p.center <= step; }));
        const glm::uvec2 grid = pyr_down_grid(l.map_sizes[step + 1], r.local_size(Kernel::reduce_maps));
        r.dispatch(Kernel::reduce_maps, ReduceMapsParams{l.feature_table, step, l.map_level, pairs, frame, at_step, channels},
                   grid.x, grid.y, groups(channels * at_step, 4));
        r.pass_barrier();
    }
    const auto at_or_above = static_cast<uint32_t>(std::ranges::count_if(l.pairs, [&](const auto& p) { return p.center >= l.map_level; }));
    if (at_or_above > 0) {
        r.dispatch(Kernel::reduce_maps, ReduceMapsParams{l.feature_table, -1, l.map_level, pairs, frame, at_or_above, channels}, 1,
                   1, channels * at_or_above);
        r.pass_barrier();
    }

    timer_.record_end_of(r.commands(), Pass::center_surround);

    // 5. normalize: all feature maps, one workgroup each.
    const NormalizeParams normalize = normalize_params(l.config.normalize, l);
    r.dispatch(Kernel::normalize, NormalizeMapsParams{l.feature_table, normalize, l.map_level, frame, l.iterative_scratch}, features);
    r.pass_barrier();

    timer_.record_end_of(r.commands(), Pass::normalize);

    // 6. across_scale_sum: Ī, C̄ and ⊕ N(O_θ), then Ō.
    const cv::Size map = l.map_size();
    r.dispatch(Kernel::across_scale_sum,
               AcrossScaleSumParams{l.feature_table, pairs, l.map_level, extent(map), l.conspicuity, l.orientation_sums, frame},
               groups(map.width, r.local_size(Kernel::across_scale_sum).x), groups(map.height, r.local_size(Kernel::across_scale_sum).y),
               2 + orientations);
    r.pass_barrier();
    const auto map_words = static_cast<uint32_t>(l.map_words(l.map_level));
    r.dispatch(Kernel::across_scale_sum_orientation,
               AcrossScaleSumOrientationParams{l.orientation_sums, orientations, l.conspicuity + 2 * map_words, extent(map),
                                               normalize, l.iterative_scratch},
               1);
    r.pass_barrier();

    timer_.record_end_of(r.commands(), Pass::across_scale_sum);

    // 7. saliency.
    const WeightsConfig& w = config_.weights;
    const float total = w.intensity + w.color + w.orientation;
    r.dispatch(Kernel::saliency,
               SaliencyParams{l.conspicuity, l.saliency_scratch, l.saliency, extent(map), normalize,
                              glm::vec3(w.intensity / total, w.color / total, w.orientation / total), l.blur_taps, l.blur_reach,
                              l.iterative_scratch},
               1);
    r.pass_barrier();

    timer_.record_end_of(r.commands(), Pass::saliency);

    // 8. surprise.
    const SurpriseConfig& s = config_.surprise;
    r.dispatch(Kernel::surprise,
               SurpriseParams{l.saliency, l.surprise, l.n_previous, l.alpha, l.beta, map_words, s.A, s.B, s.xi,
                              s.formula == SurpriseFormula::as_printed ? 1u : 0u,
                              s.memory == SurpriseMemory::accumulate ? 1u : 0u},
               1);
    timer_.record_end_of(r.commands(), Pass::surprise);
    arena_->record_download(r.commands(), l.download_begin, options_.keep_features ? l.features_end : l.maps_end);
    r.end();
}

void VulkanEngine::download_all() {
    if (!arena_->staged()) return;
    Recorder copy(*gpu_, *arena_);
    copy.begin();
    arena_->record_download(copy.commands(), 0, arena_->words());
    copy.end();
    copy.submit_and_wait();
}

}  // namespace saccade::vulkan

namespace saccade {

std::vector<const Maps*> process_vulkan_batch(const std::vector<IttiEngine*>& engines, const std::vector<cv::Mat>& frames) {
    std::vector<vulkan::VulkanEngine*> streams;
    std::vector<VkCommandBuffer> commands;
    for (std::size_t i = 0; i < engines.size(); ++i) {
        streams.push_back(static_cast<vulkan::VulkanEngine*>(engines[i]));
        streams.back()->stage(frames[i]);
        commands.push_back(streams.back()->commands());
    }
    std::vector<const Maps*> maps;
    if (streams.empty()) return maps;
    streams.front()->gpu().context.submit_and_wait(commands);
    for (vulkan::VulkanEngine* stream : streams) maps.push_back(&stream->collect());
    return maps;
}

std::unique_ptr<IttiEngine> make_vulkan_engine(const Config& config, const PipelineOptions& options) {
    return std::make_unique<vulkan::VulkanEngine>(config, options);
}

}  // namespace saccade
