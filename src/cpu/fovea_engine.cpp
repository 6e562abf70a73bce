// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The CPU backend of the goncalves model: the fovea, its Gaussian-derivative and motion maps, the
// stereo disparity where a right image comes with the frame, and the saliency, on one frame, with
// the previous frame's fovea kept for the frame difference.
#include "cpu/fovea_passes.hpp"
#include "engine.hpp"
#include "fovea_inputs.hpp"

namespace saccade {

namespace {

class CpuFoveaEngine final : public Engine {
public:
    explicit CpuFoveaEngine(const Config& config)
        : config_(config.goncalves), kernels_(model::make_derivative_kernels(config.goncalves)) {}

    void set_fovea_inputs(const FoveaInputs& inputs) override { inputs_ = inputs; }

    const Maps& process(const cv::Mat& bgr) override {
        FoveaMaps& f = maps_.fovea;
        prepare_fovea(inputs_, config_, bgr.size(), f);
        cpu::fovea(bgr, f.windows, config_.size, f.F);
        // ΔF needs the previous frame's F over the same windows; a moved fovea has none.
        const bool primed = primed_ && bgr.size() == maps_.input_size && f.windows == previous_windows_;
        if (primed)
            cv::subtract(f.F, previous_, f.difference);
        else
            f.difference = cv::Mat::zeros(f.F.size(), CV_32F);
        f.F.copyTo(previous_);
        previous_windows_ = f.windows;
        cpu::gaussian_derivatives(f.F, f.difference, config_.size, kernels_, features_, scratch_);
        f.I0 = features_.I0, f.I1 = features_.I1, f.I2 = features_.I2, f.M = features_.M;
        stereo(f);
        cpu::fovea_saliency(features_, f.D, f.E, f.P, f.T, f.H, inputs_.weights.value_or(config_.profiles[config_.profile]), f.S);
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
    void stereo(FoveaMaps& f) {
        if (inputs_.right.empty()) {
            f.I2_right.release();
            f.D.create(f.F.size(), CV_32F);
            f.D.setTo(0);
            return;
        }
        cpu::fovea(inputs_.right, f.windows, config_.size, right_F_);
        cpu::magnitudes(right_F_, config_.size, kernels_, 2, f.I2_right, scratch_);
        cpu::disparity(f.I2, f.I2_right, f.windows, config_, shift_, f.D);
    }

    GoncalvesConfig config_;
    model::DerivativeKernels kernels_;
    FoveaInputs inputs_;
    cpu::DerivativeMaps features_;
    std::array<cv::Mat, 2> scratch_;
    cv::Mat previous_, right_F_, shift_;
    std::vector<cv::Rect> previous_windows_;
    bool primed_ = false;
    long frame_index_ = 0;
    Maps maps_;
};

}  // namespace

std::unique_ptr<Engine> make_cpu_fovea_engine(const Config& config) { return std::make_unique<CpuFoveaEngine>(config); }

}  // namespace saccade
