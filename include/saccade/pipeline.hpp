// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "saccade/backend.hpp"
#include "saccade/config.hpp"
#include "saccade/export.hpp"
#include "saccade/maps.hpp"

namespace saccade SACCADE_EXPORT {

// The Itti model for one camera stream: passes 1–8 of the pass table on each frame (saliency and
// surprise), with the surprise beliefs kept from frame to frame. The goncalves model has its own
// pipeline, saccade::FoveaPipeline (saccade/fovea_pipeline.hpp).
class Pipeline {
public:
    // Backend::vulkan throws saccade::Error when no Vulkan device is usable (no loader, no driver,
    // no compute queue); Backend::automatic then takes the CPU and says why in notice(). Throws
    // saccade::Error for a configuration of model goncalves.
    explicit Pipeline(const Config& config, Backend backend = Backend::cpu, PipelineOptions options = {});
    ~Pipeline();
    Pipeline(Pipeline&&) noexcept;
    Pipeline& operator=(Pipeline&&) noexcept;

    // frame: 8-bit BGR (also accepted: 8-bit grey, BGRA, and 16-bit versions of these, converted).
    // Throws saccade::Error for an empty frame, an unsupported type or a frame smaller than
    // config.min_frame_side(). A change of frame size reallocates and restarts the beliefs.
    const Maps& process(const cv::Mat& frame);
    // The top-down bias w_f of S = Σ w_f N(F̄_f) / Σ w_f for the frames that follow
    // (config().weights until then). Throws saccade::Error for a weight out of range (as
    // weights.* of the configuration).
    void set_weights(const WeightsConfig& weights);
    const WeightsConfig& weights() const;
    // Forget the surprise beliefs: the next frame is a first frame, with LS = 0. Call it when the
    // camera moved: LS is defined on frames without motion between them, and across a motion it
    // measures the change of viewpoint.
    void reset();
    // The device memory this stream holds for its frame size: the Vulkan backend's arena (every
    // plane of a frame), allocated at the first frame of each size; 0 before it and on the CPU.
    std::size_t device_memory_bytes() const;
    Backend backend() const;  // the backend that runs: cpu or vulkan, never automatic
    // Why Backend::automatic fell back to the CPU, in one line; empty when it did not. It falls
    // back at construction when no device works, and at process() when the device is lost
    // (Backend::vulkan then throws saccade::DeviceLost; a new Pipeline gets a fresh device).
    const std::string& notice() const;
    const Config& config() const;

private:
    class Implementation;
    std::unique_ptr<Implementation> impl_;
};

// Several camera streams, each with its own surprise beliefs, one frame per stream in each call.
// On the Vulkan backend the streams' frames go to the device in one submission.
class PipelineBatch {
public:
    PipelineBatch(const Config& config, int streams, Backend backend = Backend::cpu, PipelineOptions options = {});
    ~PipelineBatch();
    PipelineBatch(PipelineBatch&&) noexcept;
    PipelineBatch& operator=(PipelineBatch&&) noexcept;

    // frames[i] is stream i's next frame (as Pipeline::process takes it; the streams' sizes may
    // differ). Returns stream i's maps at [i], owned by the batch until the next call. Throws
    // saccade::Error for a wrong number of frames or a bad frame, naming the stream.
    std::vector<const Maps*> process(const std::vector<cv::Mat>& frames);
    void reset();  // every stream
    int streams() const;
    Backend backend() const;  // cpu or vulkan, as Pipeline::backend()
    // As Pipeline::notice(): when the device is lost, Backend::automatic runs that call's frames
    // again on the CPU and every stream goes on there; Backend::vulkan throws saccade::DeviceLost.
    const std::string& notice() const;

private:
    class Implementation;
    std::unique_ptr<Implementation> impl_;
};

}  // namespace saccade
