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
#include "vulkan/pass_timer.hpp"
#include "vulkan/push_constants.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

namespace {

// Where the planes live in the arena, in words. First what is uploaded every frame (the primed
// flag, the windows, the kernel taps, the weights, E, P, T, H, the BGR8 frame and the right
// one), then what stays on the device, last what is downloaded.
// Numbers the shaders read are floats, read through ld().
struct FoveaLayout {
    FoveaLayout(const GoncalvesConfig& config, cv::Size input) {
        cells = static_cast<uint32_t>(config.levels * config.size * config.size);
        uint32_t next = 0;
        const auto take = [&next](uint32_t words) {
            const uint32_t at = next;
            next += words;
            return at;
        };
        primed = take(1);
        unprimed = take(1);  // 0.0: the right image's fovea has no frame difference
        windows = take(4 * config.levels);
        taps = take(3 * (2 * config.radius() + 1));
        weights = take(9);
        maps = take(4 * cells);  // E, P, T, H
        const auto frame_words = static_cast<uint32_t>(input.area());  // a word per pixel (shaders/frame.glsl)
        frame = take(frame_words);
        right = take(frame_words);
        upload_end = next;
        previous = take(cells);
        F_right = take(cells);
        difference_right = take(cells);  // 0
        previous_right = take(cells);
        shift = take(cells);
        download_begin = next;
        F = take(cells);
        difference = take(cells);
        features = take(4 * cells);  // I0, I1, I2, M
        features_right = take(4 * cells);  // of them only I2 is used
        D = take(cells);
        S = take(cells);
        total = next;
    }
    uint32_t I2(uint32_t stack) const { return stack + 2 * cells; }
    uint32_t cells, primed, unprimed, windows, taps, weights, maps, frame, right, upload_end, previous, F_right, difference_right,
        previous_right, shift, download_begin, F, difference, features, features_right, D, S, total;
};

class VulkanFoveaEngine final : public FoveaEngine {
public:
    // The kernels record() dispatches: the only ones this model's device compiles.
    static constexpr std::array kernels{Kernel::fovea, Kernel::gaussian_derivatives, Kernel::disparity, Kernel::fovea_saliency};

    VulkanFoveaEngine(const Config& config, const PipelineOptions& options)
        : config_(config.goncalves),
          kernels_(model::make_derivative_kernels(config.goncalves)),
          gpu_(shared_gpu(options.device)),
          timer_(gpu_->context) {
        gpu_->prepare(kernels);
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
        for (int m = 0; const cv::Mat* map : {&f.E, &f.P, &f.T, &f.H})
            map->copyTo(plane(l.maps + static_cast<uint32_t>(m++) * l.cells));
        arena_->write_bgrx8(l.frame, bgr);
        if (stereo_) arena_->write_bgrx8(l.right, inputs.right);
    }

    void record(cv::Size input) {
        const FoveaLayout& l = *layout_;
        Recorder& r = *recorder_;
        const auto size = static_cast<uint32_t>(config_.size), levels = static_cast<uint32_t>(config_.levels);
        r.begin();
        arena_->record_upload(r.commands(), 0, l.upload_end);
        timer_.record_start(r.commands());
        const auto width = static_cast<uint32_t>(input.width);
        r.dispatch(Kernel::fovea, FoveaParams{l.frame, width, l.windows, size, levels, l.F, l.difference, l.previous, l.primed},
                   groups(l.cells, r.local_size(Kernel::fovea).x));
        if (stereo_)
            r.dispatch(Kernel::fovea,
                       FoveaParams{l.right, width, l.windows, size, levels, l.F_right, l.difference_right, l.previous_right, l.unprimed},
                       groups(l.cells, r.local_size(Kernel::fovea).x));
        r.pass_barrier();
        timer_.record_end_of(r.commands(), Pass::fovea);
        const auto derivatives = [&](uint32_t F, uint32_t difference, uint32_t features) {
            r.dispatch(Kernel::gaussian_derivatives, GaussianDerivativesParams{F, difference, features, l.taps, kernels_.radius, size, levels},
                       groups(size, r.local_size(Kernel::gaussian_derivatives).x), groups(size * levels, r.local_size(Kernel::gaussian_derivatives).y));
        };
        derivatives(l.F, l.difference, l.features);
        if (stereo_) derivatives(l.F_right, l.difference_right, l.features_right);
        r.pass_barrier();
        timer_.record_end_of(r.commands(), Pass::gaussian_derivatives);
        r.dispatch(Kernel::disparity,
                   DisparityParams{l.I2(l.features), l.I2(l.features_right), l.windows, l.shift, l.D, size, levels, config_.disparity_range,
                                   config_.disparity_patch, stereo_ ? 1u : 0u},
                   1);
        r.pass_barrier();
        timer_.record_end_of(r.commands(), Pass::disparity);
        r.dispatch(Kernel::fovea_saliency, FoveaSaliencyParams{l.features, l.D, l.maps, l.S, l.cells, l.weights}, 1);
        timer_.record_end_of(r.commands(), Pass::fovea_saliency);
        arena_->record_download(r.commands(), l.download_begin, l.total);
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
