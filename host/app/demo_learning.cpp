// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/demo_learning.hpp"

#include <numeric>
#include <vector>

#include "app/cli_support.hpp"
#include "app/output_files.hpp"
#include "saccade/fovea_pipeline.hpp"
#include "sim/learning/finding_stats.hpp"
#include "sim/learning/sign_views.hpp"
#include "sim/learning/weight_policy.hpp"

namespace saccade::cli {

namespace {

constexpr int views_per_seed = 10;

nlohmann::ordered_json to_json(const FindingStats& stats) {
    return {{"mean", stats.mean}, {"std", stats.std}, {"seeds", stats.seeds}, {"views_per_seed", stats.views_per_seed}};
}

}  // namespace

LearnedWeights learned_weights(const LearningOptions& options, Profile behaviour, unsigned seed, const std::filesystem::path& out,
                               Backend backend, const PipelineOptions& pipeline_options) {
    Config config;
    config.model = Model::goncalves;
    FoveaPipeline pipeline(config, backend, pipeline_options);
    const QLearningConfig learning{.episodes = options.episodes > 0 ? options.episodes : QLearningConfig{}.episodes, .seed = seed};
    nlohmann::ordered_json summary;
    WeightPolicy policy = [&] {
        if (options.episodes == 0) {
            summary["policy"] = options.policy_file;
            return WeightPolicy::load(options.policy_file);
        }
        SignViews views(seed, learning_camera());
        WeightPolicy learned = learn_weights(pipeline, views, behaviour, default_actions(config.goncalves), learning);
        const std::filesystem::path file = output_path(make_output_folder(out), "policy.json");
        learned.save(file);
        summary["policy"] = file.string();
        summary["episodes"] = options.episodes;
        return learned;
    }();
    const int best = policy.best(behaviour, State::BU_s);
    summary["action"] = policy.actions()[best].name;
    std::vector<unsigned> seeds(static_cast<std::size_t>(options.held_out));
    std::iota(seeds.begin(), seeds.end(), seed + 1);
    const TaskWeights uniform{1, 1, 1, 1, 1, 1, 1, 1, 1};
    const TaskWeights& weights = policy.weights(behaviour, State::BU_s);
    summary["fixations_to_find"] = {
        {"learned", to_json(fixations_to_find_over(pipeline, learning_camera(), seeds, views_per_seed, learning.max_fixations, weights))},
        {"uniform", to_json(fixations_to_find_over(pipeline, learning_camera(), seeds, views_per_seed, learning.max_fixations, uniform))},
        {"not_found_counts_as", learning.max_fixations + 1}};
    return {weights, policy.actions()[best].name, summary};
}

}  // namespace saccade::cli
