// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The Vulkan backend of the goncalves model: the passes fovea, gaussian_derivatives, disparity and
// saliency as compute shaders over one arena, recorded once per frame size into one command
// buffer, and again when a right image starts or stops coming with the frames (the right image's
// fovea and I^(2) are then recorded or left out). The previous frame's fovea stays on the device
// for the frame difference.
#include <algorithm>
#include <array>

#include "model/derivative_kernels.hpp"
#include "engine.hpp"
#include "fovea_inputs.hpp"
#include "vulkan/arena.hpp"
#include "vulkan/gpu.hpp"
#include "vulkan/fovea_layout.hpp"
#include "vulkan/pass_timer.hpp"
#include "vulkan/passes/fovea_passes.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

namespace {

// The passes in the order of goncalves_passes (src/vulkan/passes/, one file each).
constexpr std::array goncalves_records{&fovea_pass, &gaussian_derivatives_pass, &disparity_pass, &fovea_saliency_pass};
static_assert(goncalves_records.size() == goncalves_passes.size());


class VulkanFoveaEngine final : public FoveaEngine {
public:

    VulkanFoveaEngine(const Config& config, const PipelineOptions& options)
        : config_(config.goncalves),
          kernels_(model::make_derivative_kernels(config.goncalves)),
          gpu_(shared_gpu(options.device)),
          timer_(gpu_->context) {
        gpu_->prepare(kernels_of(goncalves_records));
    }

    const FoveaMaps& process(const cv::Mat& bgr, const FoveaInputs& inputs) override {
        FoveaMaps& f = maps_;
        prepare_fovea(inputs, config_, bgr.size(), f);
        if (!layout_ || bgr.size() != maps_.input_size) allocate(bgr.size());
        const bool stereo = !inputs.right.empty();
        if (stereo != stereo_) {
            stereo_ = stereo;
            record(bgr.size());  // the previous submission has completed: process() waits for it
        }
        f.I2_right = stereo ? plane(layout_->I2(layout_->features_right)) : cv::Mat();
        upload(bgr, inputs, primed_ && f.windows == previous_windows_);
        recorder_->submit_and_wait();
        timer_.read(maps_.pass_times);
        previous_windows_ = f.windows;
        primed_ = true;
        maps_.frame_index = frame_index_++;
        return maps_;
    }

    void reset() override {
        primed_ = false;
        frame_index_ = 0;
    }

private:
    cv::Mat plane(uint32_t offset) const {
        return cv::Mat(config_.levels * config_.size, config_.size, CV_32F, arena_->host_float(offset));
    }

    void allocate(cv::Size input) {
        recorder_.reset();
        arena_.reset();
        layout_.reset();
        auto layout = std::make_unique<FoveaLayout>(config_, input);
        arena_ = std::make_unique<Arena>(gpu_->context, layout->total);
        recorder_ = std::make_unique<Recorder>(*gpu_, *arena_);
        layout_ = std::move(layout);
        *arena_->host_float(layout_->unprimed) = 0.0f;
        float* taps = arena_->host_float(layout_->taps);
        for (const std::vector<float>& order : kernels_.taps) taps = std::copy(order.begin(), order.end(), taps);
        record(input);
        primed_ = false;
        frame_index_ = 0;
        maps_.input_size = input;
        FoveaMaps& f = maps_;
        const FoveaLayout& l = *layout_;
        f.F = plane(l.F), f.difference = plane(l.difference), f.S = plane(l.S);
        f.I0 = plane(l.features), f.I1 = plane(l.features + l.cells), f.I2 = plane(l.features + 2 * l.cells);
        f.M = plane(l.features + 3 * l.cells);
        f.D = plane(l.D);
    }

    void upload(const cv::Mat& bgr, const FoveaInputs& inputs, bool primed) {
        const FoveaLayout& l = *layout_;
        const FoveaMaps& f = maps_;
        *arena_->host_float(l.primed) = primed ? 1.0f : 0.0f;
        float* window = arena_->host_float(l.windows);
        for (const cv::Rect& w : f.windows)
            for (const int v : {w.x, w.y, w.width, w.height}) *window++ = static_cast<float>(v);
        const TaskWeights w = inputs.weights.value_or(config_.profiles[config_.profile]);
        std::ranges::copy(std::array{w.I0, w.I1, w.I2, w.M, w.D, w.E, w.P, w.T, w.H}, arena_->host_float(l.weights));
        for (int m = 0; const cv::Mat* map : {&f.E, &f.P, &f.T, &f.H, &f.W})
            map->copyTo(plane(l.maps + static_cast<uint32_t>(m++) * l.cells));
        arena_->write_bgrx8(l.frame, bgr);
        if (stereo_) arena_->write_bgrx8(l.right, inputs.right);
    }

    void record(cv::Size input) {
        Recorder& r = *recorder_;
        r.begin();
        arena_->record_upload(r.commands(), 0, layout_->upload_end);
        timer_.record_start(r.commands());
        record_passes(goncalves_records,
                      FoveaRecording{r, *layout_, config_, static_cast<uint32_t>(input.width), stereo_, kernels_.radius}, timer_);
        arena_->record_download(r.commands(), layout_->download_begin, layout_->total);
        r.end();
    }

    GoncalvesConfig config_;
    model::DerivativeKernels kernels_;
    std::shared_ptr<Gpu> gpu_;
    PassTimer timer_;
    std::unique_ptr<FoveaLayout> layout_;
    std::unique_ptr<Arena> arena_;
    std::unique_ptr<Recorder> recorder_;  // after arena_: destroyed before it
    std::vector<cv::Rect> previous_windows_;
    bool primed_ = false;
    bool stereo_ = false;  // as recorded
    long frame_index_ = 0;
    FoveaMaps maps_;
};

}  // namespace

}  // namespace saccade::vulkan

namespace saccade {

std::unique_ptr<FoveaEngine> make_vulkan_fovea_engine(const Config& config, const PipelineOptions& options) {
    return std::make_unique<vulkan::VulkanFoveaEngine>(config, options);
}

}  // namespace saccade
