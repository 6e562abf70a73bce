// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstddef>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "saccade/backend.hpp"
#include "saccade/config.hpp"
#include "saccade/export.hpp"
#include "saccade/fovea.hpp"

namespace saccade SACCADE_EXPORT {

// Gonçalves' model for one camera stream (model: goncalves): the fovea, its Gaussian-derivative
// and motion features, the stereo disparity and the task-weighted saliency S on each frame, with
// the previous frame's fovea kept for the frame difference. The Itti model is saccade::Pipeline.
class FoveaPipeline {
public:
    // Backend::vulkan throws saccade::Error when no Vulkan device is usable; Backend::automatic
    // then takes the CPU and says why in notice(). Throws saccade::Error for a configuration of
    // model itti.
    explicit FoveaPipeline(const Config& config, Backend backend = Backend::cpu, PipelineOptions options = {});
    ~FoveaPipeline();
    FoveaPipeline(FoveaPipeline&&) noexcept;
    FoveaPipeline& operator=(FoveaPipeline&&) noexcept;

    // frame: as Pipeline::process takes it, with its fovea centre, region maps, weights and right
    // image (saccade/fovea.hpp; the defaults when left empty). Throws saccade::Error for a bad
    // frame and for inputs of the wrong size, type or range, naming them.
    const FoveaMaps& process(const cv::Mat& frame, const FoveaInputs& inputs = {});
    // Forget the previous frame: the next one has ΔF = 0 (M = 0).
    void reset();
    // The Vulkan backend's arena for the frame size; 0 before the first frame and on the CPU.
    std::size_t device_memory_bytes() const;
    Backend backend() const;  // cpu or vulkan, as Pipeline::backend()
    // As Pipeline::notice(): why Backend::automatic runs on the CPU, at construction or after the
    // device was lost (Backend::vulkan then throws saccade::DeviceLost).
    const std::string& notice() const;
    const Config& config() const;

private:
    class Implementation;
    std::unique_ptr<Implementation> impl_;
};

}  // namespace saccade
