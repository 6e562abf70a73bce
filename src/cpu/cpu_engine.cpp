// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The CPU reference backend: the pass table run in order on one frame, every buffer allocated
// once per frame size (Workspace) and reused, the independent maps of a pass spread over
// OpenCV's thread pool. Each pass's wall time goes to Maps::pass_times (cpu/pass_clock.hpp).
#include <algorithm>

#include <opencv2/core/utility.hpp>

#include "cpu/pass_clock.hpp"
#include "cpu/passes.hpp"
#include "engine.hpp"
#include "model/feature_maps.hpp"
#include "frame_surround.hpp"

namespace saccade {

namespace {

class CpuEngine final : public IttiEngine {
public:
    CpuEngine(const Config& config, const PipelineOptions& options)
        : config_(config), options_(options), kernels_(model::make_gabor_kernels(config.gabor)) {}

    const Maps& process(const cv::Mat& bgr) override {
        if (bgr.size() != maps_.input_size) allocate(bgr.size());
        build_pyramids(bgr);
        feature_maps();
        clock_.time(Pass::across_scale_sum, [&] { conspicuity_maps(); });
        clock_.time(Pass::saliency, [&] {
            cpu::saliency(conspicuity_, config_.weights, config_.normalize, config_.saliency.blur, saliency_, scratch_);
        });
        clock_.time(Pass::surprise, [&] { cpu::surprise(saliency_, config_.surprise, beliefs_, surprise_); });
        clock_.finish(maps_.pass_times);
        expose_inside();
        maps_.frame_index = frame_index_++;
        return maps_;
    }

    void set_weights(const WeightsConfig& weights) override { config_.weights = weights; }

    void reset() override {
        beliefs_.primed = false;
        frame_index_ = 0;
    }

private:
    int orientations() const { return config_.gabor.orientations; }
    std::size_t colour_maps() const { return pairs_.size() * colour_channels; }
    int map_level() const { return scales_.map_level; }
    int first_center() const { return scales_.centers.front(); }

    // The scales of this frame size (Config::for_frame), the level sizes, every buffer.
    void allocate(cv::Size input) {
        scales_ = config_.for_frame(input.width, input.height).feature_maps;
        pairs_ = center_surround_pairs(scales_);
        const int levels = std::ranges::max(scales_.centers) + std::ranges::max(scales_.deltas) + 1;
        // The pyramid of the frame with its surround; the maps of the frame alone.
        surround_level_ = surround_level(scales_);
        surround_width_ = surround_width(surround_level_);
        sizes_ = level_sizes(input + cv::Size(2 * surround_width_, 2 * surround_width_), levels);
        pyramid_.assign(levels, {});
        intensity_.assign(levels, {});
        orientation_.assign(orientations(), std::vector<cv::Mat>(levels));
        gabor_scratch_.assign(orientations() * levels, {});
        differences_.assign(pairs_.size(), {});
        surround_scratch_.assign(pairs_.size(), {});
        const std::size_t count = pairs_.size() * feature_channels(orientations());
        features_.assign(count, {});
        at_map_.assign(count, {});
        normalised_.assign(count, {});
        feature_scratch_.assign(count, {});
        for (std::size_t k = 0; k < count; ++k) {
            const auto [c, s] = pairs_[k % pairs_.size()];
            features_[k] = {feature_map_name(static_cast<int>(k / pairs_.size()), orientations()), c, s, {}};
        }
        orientation_sums_.assign(orientations(), {});
        make_sum_inputs();
        make_jobs();
        clock_.resize_jobs(std::max(pyramid_jobs_.size(), orientation_jobs_.size()));
        beliefs_ = {};
        frame_index_ = 0;
        maps_ = {};
        maps_.input_size = input;
        maps_.map_level = map_level();
    }

    // Passes 1–3: channels at level 0, the (I, RG, BY) pyramid, Gabor energy on the levels that
    // center–surround reads; with the Gabor maps, the colour half of passes 4–5, which reads only
    // the pyramid too: one pool region for both, the largest jobs first.
    void build_pyramids(const cv::Mat& bgr) {
        clock_.time(Pass::channels, [&] { cpu::channels(surround_.make(bgr, surround_level_), config_.channels, pyramid_[0]); });
        clock_.time(Pass::pyr_down, [&] {
            for (std::size_t level = 1; level < pyramid_.size(); ++level)
                cpu::pyr_down(pyramid_[level - 1], sizes_.pyramid[level], pyramid_[level]);
        });
        clock_.time(Pass::gabor, [&] {  // Gabor's input
            for (std::size_t level = first_center(); level < pyramid_.size(); ++level)
                cv::extractChannel(pyramid_[level], intensity_[level], 0);
        });
        clock_.time_region([&] {
            cv::parallel_for_(cv::Range(0, static_cast<int>(pyramid_jobs_.size())), [&](const cv::Range& range) {
                for (int job = range.start; job < range.end; ++job) {
                    const PyramidJob& pyramid_job = pyramid_jobs_[job];
                    if (pyramid_job.colour) {
                        colour_features(job, pyramid_job.index);
                    } else {
                        const int theta = pyramid_job.index, level = pyramid_job.level;
                        clock_.time_job(job, Pass::gabor, [&] {
                            cpu::gabor(intensity_[level], kernels_, theta, orientation_[theta][level],
                                       gabor_scratch_[(level - first_center()) * orientations() + theta]);
                        });
                    }
                }
            });
        });
    }

    // Feature map k from its centre–surround difference: its contrast, its reduction to the map
    // level (pass 4) and its N(·) there (pass 5).
    void finish_feature(std::size_t job, std::size_t k, const cv::Mat& difference, int plane, Contrast contrast) {
        const int c = features_[k].center;
        clock_.time_job(job, Pass::center_surround, [&] {
            cpu::contrast(difference, plane, contrast, features_[k].map);
            cpu::to_map_level(features_[k].map, c, map_level(), sizes_.maps, at_map_[k], feature_scratch_[k]);
        });
        clock_.time_job(job, Pass::normalize, [&] { cpu::normalize(features_[k].map, at_map_[k], config_.normalize, normalised_[k]); });
    }

    // Passes 4–5 for pair p of the colour channels: (I, RG, BY)(c) − (I, RG, BY)(s)↑, and from it
    // the I, RG±, BY± feature maps; `job` is its slot in the pass clock.
    void colour_features(std::size_t job, int p) {
        const int c = pairs_[p].center, s = pairs_[p].surround;  // not a structured binding: the lambda captures them
        clock_.time_job(job, Pass::center_surround, [&] {
            cpu::center_surround(pyramid_[c], pyramid_[s], s - c, sizes_.maps[c], differences_[p], surround_scratch_[p]);
        });
        for (int ch = 0; ch < colour_channels; ++ch)
            finish_feature(job, ch * pairs_.size() + p, differences_[p], saccade::colour_features[ch].plane,
                           saccade::colour_features[ch].contrast);
    }

    // Passes 4–5 for the orientations: the 24 center–surround maps of the Gabor energy and their
    // N(·), the largest (lowest center level) first.
    void feature_maps() {
        clock_.time_region([&] {
            cv::parallel_for_(cv::Range(0, static_cast<int>(orientation_jobs_.size())), [&](const cv::Range& range) {
                for (int job = range.start; job < range.end; ++job) {
                    const std::size_t k = orientation_jobs_[job];
                    const int theta = static_cast<int>((k - colour_maps()) / pairs_.size());
                    const CenterSurroundPair& pair = pairs_[(k - colour_maps()) % pairs_.size()];
                    const int c = pair.center, s = pair.surround;  // not a structured binding: the lambda captures them
                    cv::Mat& difference = orientation_differences_[job];
                    clock_.time_job(job, Pass::center_surround, [&] {
                        cpu::center_surround(orientation_[theta][c], orientation_[theta][s], s - c, sizes_.maps[c], difference,
                                             orientation_scratch_[job]);
                    });
                    finish_feature(job, k, difference, 0, orientation_contrast);
                }
            });
        });
    }

    // The job lists of the two regions above, made once: by level, the largest maps first.
    void make_jobs() {
        pyramid_jobs_.clear();
        orientation_jobs_.clear();
        for (int level = first_center(); level < static_cast<int>(pyramid_.size()); ++level) {
            for (int theta = 0; theta < orientations(); ++theta) pyramid_jobs_.push_back({false, theta, level});
            for (std::size_t p = 0; p < pairs_.size(); ++p) {
                if (pairs_[p].center != level) continue;
                pyramid_jobs_.push_back({true, static_cast<int>(p), level});
                for (int theta = 0; theta < orientations(); ++theta)
                    orientation_jobs_.push_back(colour_maps() + theta * pairs_.size() + p);
            }
        }
        orientation_differences_.assign(orientation_jobs_.size(), {});
        orientation_scratch_.assign(orientation_jobs_.size(), {});
    }

    std::vector<const cv::Mat*> normalised_range(std::size_t first, std::size_t count) const {
        std::vector<const cv::Mat*> maps;
        for (std::size_t k = first; k < first + count; ++k) maps.push_back(&normalised_[k]);
        return maps;
    }

    // The inputs of each ⊕ of pass 6, made once per frame size: C̄ first (the largest sum), then
    // one per orientation, then Ī.
    void make_sum_inputs() {
        const std::size_t n = pairs_.size();
        sum_inputs_.assign(2 + orientations(), {});
        sum_inputs_[0] = normalised_range(n, (colour_channels - 1) * n);
        for (int theta = 0; theta < orientations(); ++theta)
            sum_inputs_[1 + theta] = normalised_range(colour_maps() + theta * n, n);
        sum_inputs_[1 + orientations()] = normalised_range(0, n);
    }

    // Pass 6: Ī = ⊕ N(I), C̄ = ⊕ [N(RG+) + N(RG−) + N(BY+) + N(BY−)], Ō = Σ_θ N(⊕ N(O_θ)). The
    // sums are independent: one job each; Ō adds the orientations in order afterwards.
    void conspicuity_maps() {
        cv::parallel_for_(cv::Range(0, static_cast<int>(sum_inputs_.size())), [&](const cv::Range& range) {
            for (int job = range.start; job < range.end; ++job) {
                if (job == 0) {
                    cpu::across_scale_sum(sum_inputs_[job], conspicuity_[1]);
                } else if (job <= orientations()) {
                    cv::Mat& sum = orientation_sums_[job - 1];
                    cpu::across_scale_sum(sum_inputs_[job], sum);
                    cpu::normalize(sum, sum, config_.normalize, sum);
                } else {
                    cpu::across_scale_sum(sum_inputs_[job], conspicuity_[0]);
                }
            }
        });
        cv::Mat& O = conspicuity_[2];
        O.create(sizes_.maps[map_level()], CV_32F);
        O.setTo(0);
        for (int theta = 0; theta < orientations(); ++theta) O += orientation_sums_[theta];
    }

    // Maps: the frame's part of each map (the maps are of the frame with its surround), as
    // headers into them.
    void expose_inside() {
        const cv::Rect inside = inside_frame(maps_.input_size, surround_width_, map_level());
        for (int f = 0; f < feature_count; ++f) maps_.conspicuity[f] = conspicuity_[f](inside);
        maps_.saliency = saliency_(inside);
        maps_.surprise = surprise_(inside);
        if (!options_.keep_features) return;
        maps_.features.resize(features_.size());
        for (std::size_t k = 0; k < features_.size(); ++k) {
            maps_.features[k] = features_[k];
            maps_.features[k].map = features_[k].map(inside_frame(maps_.input_size, surround_width_, features_[k].center));
        }
    }

    Config config_;
    PipelineOptions options_;
    FeatureMapsConfig scales_;  // of this frame size (Config::for_frame)
    std::vector<CenterSurroundPair> pairs_;
    int surround_level_ = 0, surround_width_ = 0;  // of the frame's surround (frame_surround.hpp), frame pixels
    LevelSizes sizes_;        // the pyramid's of the frame with its surround; the maps' of the frame
    FrameSurround surround_;
    model::GaborKernels kernels_;

    std::vector<cv::Mat> pyramid_;                   // CV_32FC3 (I, RG, BY), levels 0 … L−1
    std::vector<cv::Mat> intensity_;                 // I alone, on the levels Gabor reads
    std::vector<std::vector<cv::Mat>> orientation_;  // [θ][level] Gabor energy
    std::vector<cv::Mat> gabor_scratch_;
    std::vector<cv::Mat> differences_;               // [pair] (I, RG, BY)(c) − (I, RG, BY)(s)↑
    std::vector<cv::Mat> surround_scratch_;          // [pair] the interpolated surround
    std::vector<cv::Mat> orientation_differences_;   // [orientation job] O_θ(c) − O_θ(s)↑
    std::vector<cv::Mat> orientation_scratch_;       // [orientation job]
    std::vector<FeatureMap> features_;               // the raw feature maps, at their centre level
    std::vector<cv::Mat> at_map_;                    // each brought to the map level
    std::vector<cv::Mat> normalised_;                // N(·) of each, at the map level
    std::vector<cv::Mat> feature_scratch_;
    std::vector<cv::Mat> orientation_sums_;
    struct PyramidJob {
        bool colour;  // colour_features(index), else Gabor at orientation index
        int index, level;
    };
    std::vector<PyramidJob> pyramid_jobs_;
    std::vector<std::size_t> orientation_jobs_;  // indices into features_
    std::vector<std::vector<const cv::Mat*>> sum_inputs_;  // [job] the maps of one ⊕ of pass 6
    std::array<cv::Mat, feature_count> conspicuity_;  // of the frame with its surround
    cv::Mat saliency_, surprise_;
    cv::Mat scratch_;
    cpu::SurpriseState beliefs_;
    cpu::PassClock clock_{itti_passes};
    Maps maps_;
    long frame_index_ = 0;
};

}  // namespace

std::unique_ptr<IttiEngine> make_cpu_engine(const Config& config, const PipelineOptions& options) {
    return std::make_unique<CpuEngine>(config, options);
}

}  // namespace saccade
