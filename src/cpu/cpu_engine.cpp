// The CPU reference backend: the pass table run in order on one frame, every buffer allocated
// once per frame size (Workspace) and reused, the independent maps of a pass spread over
// OpenCV's thread pool.
#include <opencv2/core/utility.hpp>

#include "cpu/passes.hpp"
#include "engine.hpp"
#include "feature_maps.hpp"

namespace saccade {

namespace {

class CpuEngine final : public Engine {
public:
    CpuEngine(const Config& config, const PipelineOptions& options)
        : config_(config),
          options_(options),
          pairs_(center_surround_pairs(config.feature_maps)),
          kernels_(cpu::make_gabor_kernels(config.gabor)) {}

    const Maps& process(const cv::Mat& bgr) override {
        if (bgr.size() != maps_.input_size) allocate(bgr.size());
        build_pyramids(bgr);
        feature_maps();
        conspicuity_maps();
        cpu::saliency(maps_.conspicuity, config_.weights, config_.normalize, maps_.saliency, scratch_);
        cpu::surprise(maps_.saliency, config_.surprise, beliefs_, maps_.surprise);
        maps_.frame_index = frame_index_++;
        return maps_;
    }

    void reset() override {
        beliefs_.primed = false;
        frame_index_ = 0;
    }

private:
    void allocate(cv::Size input) {
        const int levels = config_.levels();
        pyramid_.assign(levels, {});
        intensity_.assign(levels, {});
        const int orientations = config_.gabor.orientations;
        orientation_.assign(orientations, std::vector<cv::Mat>(levels));
        gabor_scratch_.assign(orientations * levels, {});
        const std::size_t colour_maps = pairs_.size() * colour_channel_names.size();
        colour_differences_.assign(pairs_.size(), {});
        features_.assign(colour_maps + pairs_.size() * orientations, {});
        normalised_.assign(features_.size(), {});
        feature_scratch_.assign(features_.size(), {});
        for (std::size_t p = 0; p < pairs_.size(); ++p) {
            for (std::size_t ch = 0; ch < colour_channel_names.size(); ++ch)
                features_[ch * pairs_.size() + p] = {colour_channel_names[ch], pairs_[p].center, pairs_[p].surround, {}};
            for (int theta = 0; theta < orientations; ++theta)
                features_[colour_maps + theta * pairs_.size() + p] = {feature_map_name(3 + theta, orientations),
                                                                       pairs_[p].center, pairs_[p].surround, {}};
        }
        orientation_sums_.assign(orientations, {});
        beliefs_ = {};
        frame_index_ = 0;
        maps_ = {};
        maps_.input_size = input;
        maps_.map_level = config_.feature_maps.map_level;
    }

    int first_center() const { return config_.feature_maps.centers.front(); }

    // Passes 1–3: channels at level 0, the (I, RG, BY) pyramid, Gabor energy on the levels that
    // center–surround reads.
    void build_pyramids(const cv::Mat& bgr) {
        cpu::channels(bgr, config_.channels, pyramid_[0]);
        for (std::size_t level = 1; level < pyramid_.size(); ++level) cpu::pyr_down(pyramid_[level - 1], pyramid_[level]);
        for (std::size_t level = first_center(); level < pyramid_.size(); ++level)
            cv::extractChannel(pyramid_[level], intensity_[level], 0);
        const int levels = static_cast<int>(pyramid_.size()) - first_center();
        const int orientations = config_.gabor.orientations;
        cv::parallel_for_(cv::Range(0, orientations * levels), [&](const cv::Range& range) {
            for (int job = range.start; job < range.end; ++job) {
                const int theta = job % orientations, level = first_center() + job / orientations;
                cpu::gabor(intensity_[level], kernels_, theta, orientation_[theta][level], gabor_scratch_[job]);
            }
        });
    }

    // Passes 4–5: the 42 center–surround maps and their N(·).
    void feature_maps() {
        cv::parallel_for_(cv::Range(0, static_cast<int>(pairs_.size())), [&](const cv::Range& range) {
            for (int p = range.start; p < range.end; ++p) {
                const auto [c, s] = pairs_[p];
                cpu::center_surround(pyramid_[c], pyramid_[s], s - c, colour_differences_[p], feature_scratch_[p]);
                for (std::size_t ch = 0; ch < colour_channel_names.size(); ++ch)
                    cv::extractChannel(colour_differences_[p], features_[ch * pairs_.size() + p].map, static_cast<int>(ch));
            }
        });
        const std::size_t colour_maps = pairs_.size() * colour_channel_names.size();
        cv::parallel_for_(cv::Range(0, static_cast<int>(features_.size())), [&](const cv::Range& range) {
            for (int k = range.start; k < range.end; ++k) {
                if (static_cast<std::size_t>(k) >= colour_maps) {
                    const int theta = static_cast<int>((k - colour_maps) / pairs_.size());
                    const auto [c, s] = pairs_[(k - colour_maps) % pairs_.size()];
                    cpu::center_surround(orientation_[theta][c], orientation_[theta][s], s - c, features_[k].map, feature_scratch_[k]);
                }
                cpu::normalize(features_[k].map, config_.normalize, normalised_[k]);
            }
        });
    }

    std::vector<cpu::LevelMap> normalised_range(std::size_t first, std::size_t count) const {
        std::vector<cpu::LevelMap> maps;
        for (std::size_t k = first; k < first + count; ++k) maps.push_back({&normalised_[k], features_[k].center});
        return maps;
    }

    // Pass 6: Ī = ⊕ N(I), C̄ = ⊕ [N(RG) + N(BY)], Ō = Σ_θ N(⊕ N(O_θ)).
    void conspicuity_maps() {
        const int level = config_.feature_maps.map_level;
        const cv::Size size = pyramid_[level].size();
        const std::size_t n = pairs_.size();
        cpu::across_scale_sum(normalised_range(0, n), level, size, maps_.conspicuity[0], scratch_);
        cpu::across_scale_sum(normalised_range(n, 2 * n), level, size, maps_.conspicuity[1], scratch_);
        cv::Mat& O = maps_.conspicuity[2];
        O.create(size, CV_32F);
        O.setTo(0);
        for (int theta = 0; theta < config_.gabor.orientations; ++theta) {
            cpu::across_scale_sum(normalised_range(3 * n + theta * n, n), level, size, orientation_sums_[theta], scratch_);
            cpu::normalize(orientation_sums_[theta], config_.normalize, orientation_sums_[theta]);
            O += orientation_sums_[theta];
        }
        if (options_.keep_features) maps_.features = features_;
    }

    Config config_;
    PipelineOptions options_;
    std::vector<CenterSurroundPair> pairs_;
    cpu::GaborKernels kernels_;

    std::vector<cv::Mat> pyramid_;                   // CV_32FC3 (I, RG, BY), levels 0 … L−1
    std::vector<cv::Mat> intensity_;                 // I alone, on the levels Gabor reads
    std::vector<std::vector<cv::Mat>> orientation_;  // [θ][level] Gabor energy
    std::vector<cv::Mat> gabor_scratch_;
    std::vector<cv::Mat> colour_differences_;        // [pair] |(I,RG,BY)(c) ⊖ (I,RG,BY)(s)|
    std::vector<FeatureMap> features_;               // the 42 raw feature maps
    std::vector<cv::Mat> normalised_;                // N(·) of each
    std::vector<cv::Mat> feature_scratch_;
    std::vector<cv::Mat> orientation_sums_;
    cv::Mat scratch_;
    cpu::SurpriseState beliefs_;
    Maps maps_;
    long frame_index_ = 0;
};

}  // namespace

std::unique_ptr<Engine> make_cpu_engine(const Config& config, const PipelineOptions& options) {
    return std::make_unique<CpuEngine>(config, options);
}

}  // namespace saccade
