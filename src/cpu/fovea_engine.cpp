// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The CPU backend of the goncalves model: the fovea, its Gaussian-derivative and motion maps, the
// stereo disparity where a right image comes with the frame, and the saliency, on one frame, with
// the previous frame's fovea kept for the frame difference.
#include "cpu/fovea_passes.hpp"
#include "cpu/pass_clock.hpp"
#include "engine.hpp"
#include "fovea_inputs.hpp"

namespace saccade {

namespace {

class CpuFoveaEngine final : public FoveaEngine {
public:
    explicit CpuFoveaEngine(const Config& config)
        : config_(config.goncalves), kernels_(model::make_derivative_kernels(config.goncalves)) {}

    const FoveaMaps& process(const cv::Mat& bgr, const FoveaInputs& inputs) override {
        FoveaMaps& f = maps_;
        prepare_fovea(inputs, config_, bgr.size(), f);
        clock_.time(Pass::fovea, [&] {
            cpu::fovea(bgr, f.windows, config_.size, f.F);
            // ΔF needs the previous frame's F over the same windows; a moved fovea has none.
            const bool primed = primed_ && bgr.size() == maps_.input_size && f.windows == previous_windows_;
            if (primed)
                cv::subtract(f.F, previous_, f.difference);
            else
                f.difference = cv::Mat::zeros(f.F.size(), CV_32F);
            f.F.copyTo(previous_);
            previous_windows_ = f.windows;
            if (!inputs.right.empty()) cpu::fovea(inputs.right, f.windows, config_.size, right_F_);
        });
        clock_.time(Pass::gaussian_derivatives, [&] {
            cpu::gaussian_derivatives(f.F, f.difference, config_.size, kernels_, features_, scratch_);
            f.I0 = features_.I0, f.I1 = features_.I1, f.I2 = features_.I2, f.M = features_.M;
            if (inputs.right.empty())
                f.I2_right.release();
            else
                cpu::magnitudes(right_F_, config_.size, kernels_, 2, f.I2_right, scratch_);
        });
        clock_.time(Pass::disparity, [&] { disparity(f); });
        clock_.time(Pass::fovea_saliency, [&] {
            cpu::fovea_saliency(features_, f.D, f.E, f.P, f.T, f.H, f.W, inputs.weights.value_or(config_.profiles[config_.profile]), f.S);
        });
        clock_.finish(f.pass_times);
        if (bgr.size() != maps_.input_size) frame_index_ = 0;
        maps_.input_size = bgr.size();
        maps_.frame_index = frame_index_++;
        primed_ = true;
        return maps_;
    }

    void reset() override {
        primed_ = false;
        frame_index_ = 0;
    }

private:
    // D from the right image's I^(2) over the same windows; D = 0 without one.
    void disparity(FoveaMaps& f) {
        if (f.I2_right.empty()) {
            f.D.create(f.F.size(), CV_32F);
            f.D.setTo(0);
            return;
        }
        cpu::disparity(f.I2, f.I2_right, f.windows, config_, shift_, f.D);
    }

    GoncalvesConfig config_;
    model::DerivativeKernels kernels_;
    cpu::DerivativeMaps features_;
    std::array<cv::Mat, 2> scratch_;
    cv::Mat previous_, right_F_, shift_;
    std::vector<cv::Rect> previous_windows_;
    bool primed_ = false;
    long frame_index_ = 0;
    cpu::PassClock clock_{goncalves_passes};
    FoveaMaps maps_;
};

}  // namespace

std::unique_ptr<FoveaEngine> make_cpu_fovea_engine(const Config& config) { return std::make_unique<CpuFoveaEngine>(config); }

}  // namespace saccade
