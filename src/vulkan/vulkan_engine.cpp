// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/vulkan_engine.hpp"

#include <algorithm>
#include <array>
#include <bit>

#include "model/gabor_kernels.hpp"
#include "model/map_kernels.hpp"
#include "vulkan/passes/itti_passes.hpp"
#include "vulkan/push_constants.hpp"

namespace saccade::vulkan {

namespace {

// The passes in the order of itti_passes (src/vulkan/passes/, one file each).
constexpr std::array itti_records{&channels_pass,  &pyr_down_pass,         &gabor_pass,    &center_surround_pass,
                                  &normalize_pass, &across_scale_sum_pass, &saliency_pass, &surprise_pass};
static_assert(itti_records.size() == itti_passes.size());

}  // namespace

VulkanEngine::VulkanEngine(const Config& config, const PipelineOptions& options, PlaneReuse reuse)
    : config_(config), options_(options), reuse_(reuse), gpu_(shared_gpu(options.device)), timer_(gpu_->context) {
    gpu_->prepare(kernels_of(itti_records));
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
    Recorder& r = *recorder_;
    r.begin();
    arena_->record_upload(r.commands(), 0, layout_->upload_end);
    timer_.record_start(r.commands());
    record_passes(itti_records, IttiRecording{r, *layout_, config_}, timer_);
    arena_->record_download(r.commands(), layout_->download_begin, options_.keep_features ? layout_->features_end : layout_->maps_end);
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
