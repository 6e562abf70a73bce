// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Itti model's passes on the Vulkan backend (pass_record.hpp), one file each, which
// VulkanEngine (vulkan_engine.cpp) records in the order of itti_passes.

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

#include "saccade/config.hpp"
#include "vulkan/frame_layout.hpp"
#include "vulkan/passes/pass_record.hpp"
#include "vulkan/push_constants.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

// What an Itti pass records with: the frame's recorder, its planes and the configuration.
struct IttiRecording {
    Recorder& r;
    const FrameLayout& l;
    const Config& config;
};
using IttiPass = PassRecord<IttiRecording>;

extern const IttiPass channels_pass, pyr_down_pass, gabor_pass, center_surround_pass, normalize_pass,
    across_scale_sum_pass, saliency_pass, surprise_pass;

inline glm::uvec2 extent(cv::Size size) { return {static_cast<uint32_t>(size.width), static_cast<uint32_t>(size.height)}; }

// The workgroups of pyr_down, channels_pyr_down and reduce_maps, of this local size and the
// kernel's block height, for a level of this size.
inline glm::uvec2 pyr_down_grid(cv::Size size, const LocalSize& group, uint32_t block_height) {
    return {groups(groups(static_cast<uint32_t>(size.width), pyr_down_block_width), group.x),
            groups(groups(static_cast<uint32_t>(size.height), block_height), group.y)};
}

// N(·)'s parameters, for normalize and for the passes that normalise again (Ō, S).
inline NormalizeParams normalize_params(const FrameLayout& l) {
    const NormalizeConfig& n = l.config.normalize;
    return {n.ceiling, n.local_max_threshold, n.flat_range, l.iterative_block};
}

}  // namespace saccade::vulkan
