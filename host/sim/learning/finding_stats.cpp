// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/learning/finding_stats.hpp"

#include <cmath>

#include "saccade/error.hpp"
#include "sim/learning/sign_views.hpp"
#include "sim/learning/weight_policy.hpp"

namespace saccade {

FindingStats fixations_to_find_over(FoveaPipeline& pipeline, const PinholeCamera& camera, const std::vector<unsigned>& seeds,
                                    int views_per_seed, int max_fixations, const TaskWeights& weights) {
    if (seeds.empty() || views_per_seed < 1) throw Error("fixations_to_find_over: at least one seed and one view a seed expected");
    std::vector<double> means;
    for (const unsigned seed : seeds) {
        SignViews views(seed, camera);
        double total = 0;
        for (int v = 0; v < views_per_seed; ++v)
            total += fixations_to_find(pipeline, views.view(static_cast<unsigned>(v)), max_fixations,
                                       [&](int) -> const TaskWeights& { return weights; });
        means.push_back(total / views_per_seed);
    }
    FindingStats stats{.seeds = static_cast<int>(seeds.size()), .views_per_seed = views_per_seed};
    for (const double m : means) stats.mean += m / static_cast<double>(means.size());
    for (const double m : means) stats.std += (m - stats.mean) * (m - stats.mean) / static_cast<double>(means.size());
    stats.std = std::sqrt(stats.std);
    return stats;
}

}  // namespace saccade
