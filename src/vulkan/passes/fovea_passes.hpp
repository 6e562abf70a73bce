// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The goncalves model's passes on the Vulkan backend (pass_record.hpp), one file each, which
// VulkanFoveaEngine (fovea_engine.cpp) records in the order of goncalves_passes.
#include <cstdint>

#include "saccade/config.hpp"
#include "vulkan/fovea_layout.hpp"
#include "vulkan/passes/pass_record.hpp"
#include "vulkan/push_constants.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

// What a goncalves pass records with: the frame's recorder, its planes, the configuration, the
// frame's width, whether a right image comes with the frames, and the derivative taps' radius.
struct FoveaRecording {
    Recorder& r;
    const FoveaLayout& l;
    const GoncalvesConfig& config;
    uint32_t input_width;
    bool stereo;
    int radius;
    uint32_t size() const { return static_cast<uint32_t>(config.size); }
    uint32_t levels() const { return static_cast<uint32_t>(config.levels); }
};
using FoveaPass = PassRecord<FoveaRecording>;

extern const FoveaPass fovea_pass, gaussian_derivatives_pass, disparity_pass, fovea_saliency_pass;

}  // namespace saccade::vulkan
