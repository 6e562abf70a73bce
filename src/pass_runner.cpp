// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "pass_runner.hpp"

#include <opencv2/imgproc.hpp>

#include "model/feature_maps.hpp"
#include "frame_surround.hpp"

namespace saccade {

namespace {

using Compute = std::function<void(const cv::Mat& input, cv::Mat& out)>;

}  // namespace

PassRunner::PassRunner(const Config& config, const cv::Mat& bgr, int device)
    : config_(config.for_frame(bgr.cols, bgr.rows)), bgr_(bgr),
      engine_(config, PipelineOptions{.keep_features = true, .device = device}, vulkan::PlaneReuse::none),
      kernels_(model::make_gabor_kernels(config.gabor)) {
    engine_.process(bgr_);
    engine_.download_all();
    const vulkan::FrameLayout& l = layout();
    const int levels = static_cast<int>(l.sizes.size());
    for (int level = 0; level < levels; ++level) {
        cv::Mat bgr;
        if (level > 0 || l.level0_on_device) cv::cvtColor(quads(l.pyramid[level], level), bgr, cv::COLOR_BGRA2BGR);
        pyramid_.push_back(bgr);
    }
    // The maps at the map level that N(·) works on: the Vulkan planes, except where the iterative
    // N(·) changed them in place; there the CPU's reduction of the Vulkan feature maps.
    for (int k = 0; k < l.feature_count; ++k) {
        cv::Mat reduced, scratch;  // a fresh buffer: the arena's plane holds the device's N(·) there
        if (config_.normalize.method == NormalizeMethod::iterative)
            cpu::to_map_level(feature(k), center_of(k), l.map_level, l.map_sizes, reduced, scratch);
        else
            reduced = map_plane(l.at_map(k));
        reduced_.push_back(reduced);
        normalised_.push_back(normalised(k));
    }

    // The frame with its surround, as both backends take it.
    const cv::Mat frame = FrameSurround().make(bgr_, l.surround_level).clone();
    if (l.level0_on_device)
        add(Pass::channels, "level 0", pyramid_[0], frame,
            [this](const cv::Mat& in, cv::Mat& out) { cpu::channels(in, config_.channels, out); });
    else
        add(Pass::channels, "level 1, with pyr_down", pyramid_[1], frame,
            [this, level0 = cv::Mat()](const cv::Mat& in, cv::Mat& out) mutable {
                cpu::channels(in, config_.channels, level0);
                cpu::pyr_down(level0, layout().sizes[1], out);
            });
    for (int level = l.level0_on_device ? 1 : 2; level < levels; ++level)
        add(Pass::pyr_down, "level " + std::to_string(level), pyramid_[level], pyramid_[level - 1],
            [size = l.sizes[level]](const cv::Mat& in, cv::Mat& out) { cpu::pyr_down(in, size, out); });
    for (int level = l.first_gabor_level; level < levels; ++level)
        for (int theta = 0; theta < l.orientations; ++theta)
            add(Pass::gabor, "θ " + std::to_string(theta) + " at level " + std::to_string(level), gabor(level, theta),
                channel(level, 0), [this, theta, scratch = cv::Mat()](const cv::Mat& in, cv::Mat& out) mutable {
                    cpu::gabor(in, kernels_, theta, out, scratch);
                });
    const int pairs = static_cast<int>(l.pairs.size());
    for (int k = 0; k < l.feature_count; ++k) {
        const auto [c, s] = l.pairs[k % pairs];
        const int ch = k / pairs;
        const std::string what = "feature map " + std::to_string(k) + " (" + feature_map_name(ch, l.orientations) + " " +
                                 std::to_string(c) + "-" + std::to_string(s) + ")";
        const bool colour = ch < colour_channels;
        const int plane = colour ? colour_features[ch].plane : 0;
        const Contrast contrast = colour ? colour_features[ch].contrast : orientation_contrast;
        const cv::Mat center = colour ? channel(c, plane) : gabor(c, ch - colour_channels);
        const cv::Mat surround = colour ? channel(s, plane) : gabor(s, ch - colour_channels);
        add(Pass::center_surround, what, feature(k), center,
            [surround, up = s - c, size = l.map_sizes[c], contrast, difference = cv::Mat(), scratch = cv::Mat()](
                const cv::Mat& in, cv::Mat& out) mutable {
                cpu::center_surround(in, surround, up, size, difference, scratch);
                cpu::contrast(difference, 0, contrast, out);
            });
        if (config_.normalize.method == NormalizeMethod::maxima)  // the iterative N(·) overwrote the device's
            add(Pass::center_surround, what + " at the map level", reduced_[k], feature(k),
                [this, center_level = c, scratch = cv::Mat()](const cv::Mat& in, cv::Mat& out) mutable {
                    cpu::to_map_level(in, center_level, layout().map_level, layout().map_sizes, out, scratch);
                });
        add(Pass::normalize, what, normalised_[k], feature(k),
            [this, k](const cv::Mat& in, cv::Mat& out) { cpu::normalize(in, reduced_[k], config_.normalize, out); });
    }
    add_across_scale_sums();
    const uint32_t n = static_cast<uint32_t>(l.map_words(l.map_level));
    const std::array<cv::Mat, 3> conspicuity{map_plane(l.conspicuity), map_plane(l.conspicuity + n),
                                             map_plane(l.conspicuity + 2 * n)};
    add(Pass::saliency, "S", map_plane(l.saliency), conspicuity[0],
        [this, conspicuity, scratch = cv::Mat()](const cv::Mat&, cv::Mat& out) mutable {
            cpu::saliency(conspicuity, config_.weights, config_.normalize, config_.saliency.blur, out, scratch);
        });
    add(Pass::surprise, "LS", map_plane(l.surprise), map_plane(l.saliency),
        [this](const cv::Mat& in, cv::Mat& out) { cpu::surprise(in, config_.surprise, beliefs_, out); });
}

// Ī = ⊕ N(I), C̄ = ⊕ [N(RG+) + N(RG−) + N(BY+) + N(BY−)], Ō = Σ_θ N(⊕ N(O_θ)), each from the
// Vulkan N(·) maps.
void PassRunner::add_across_scale_sums() {
    const vulkan::FrameLayout& l = layout();
    const int pairs = static_cast<int>(l.pairs.size());
    const auto maps = [&](int first, int count) {
        std::vector<const cv::Mat*> range;
        for (int k = first; k < first + count; ++k) range.push_back(&normalised_[k]);
        return range;
    };
    const auto sum = [](std::vector<const cv::Mat*> inputs) -> Compute {
        return [inputs](const cv::Mat&, cv::Mat& out) { cpu::across_scale_sum(inputs, out); };
    };
    const uint32_t n = static_cast<uint32_t>(l.map_words(l.map_level));
    add(Pass::across_scale_sum, "Ī", map_plane(l.conspicuity), normalised_[0], sum(maps(0, pairs)));
    add(Pass::across_scale_sum, "C̄", map_plane(l.conspicuity + n), normalised_[pairs],
        sum(maps(pairs, (colour_channels - 1) * pairs)));
    std::vector<std::vector<const cv::Mat*>> orientations;
    for (int theta = 0; theta < l.orientations; ++theta) orientations.push_back(maps((colour_channels + theta) * pairs, pairs));
    add(Pass::across_scale_sum, "Ō", map_plane(l.conspicuity + 2 * n), normalised_[colour_channels * pairs],
        [this, orientations, one = cv::Mat()](const cv::Mat&, cv::Mat& out) mutable {
            out.create(layout().map_size(), CV_32F);
            out.setTo(0);
            for (const auto& inputs : orientations) {
                cpu::across_scale_sum(inputs, one);
                cpu::normalize(one, one, config_.normalize, one);
                out += one;
            }
        });
}

void PassRunner::add(Pass pass, std::string what, cv::Mat vulkan, cv::Mat input, Compute compute) {
    Stage& stage = passes_[index(pass)];
    stage.outputs.push_back({std::move(what), std::move(vulkan), std::move(input), {}});
    stage.compute.push_back(std::move(compute));
}

void PassRunner::run_cpu(Pass pass) {
    Stage& stage = passes_[index(pass)];
    for (std::size_t i = 0; i < stage.outputs.size(); ++i) stage.compute[i](stage.outputs[i].input, stage.outputs[i].cpu);
}

double PassRunner::run_vulkan(Pass pass) {
    for (const PassTime& time : engine_.process(bgr_).pass_times)
        if (time.pass == pass_name(pass)) return time.ms;
    return 0;
}

cv::Mat PassRunner::quads(uint32_t offset, int level) const { return engine_.plane(offset, layout().sizes[level], CV_32FC4); }

cv::Mat PassRunner::channel(int level, int c) const {
    cv::Mat out;
    cv::extractChannel(quads(layout().pyramid[level], level), out, c);
    return out;
}

cv::Mat PassRunner::gabor(int level, int theta) const {
    cv::Mat out;
    cv::extractChannel(quads(layout().gabor[level] + 4 * static_cast<uint32_t>(theta / 4) * layout().plane_words(level), level),
                       out, theta % 4);
    return out;
}

cv::Mat PassRunner::feature(int k) const { return engine_.plane(layout().features[k], layout().map_sizes[center_of(k)]); }

cv::Mat PassRunner::normalised(int k) const {
    const cv::Mat entry = engine_.plane(layout().feature_table + k * vulkan::entry_words, {vulkan::entry_words, 1});
    const float lo = entry.at<float>(vulkan::entry_lo), scale = entry.at<float>(vulkan::entry_scale),
                factor = entry.at<float>(vulkan::entry_factor);
    cv::Mat out = map_plane(layout().at_map(k)).clone();
    out.forEach<float>([&](float& v, const int*) { v = ((v - lo) * scale) * factor; });
    return out;
}

}  // namespace saccade
