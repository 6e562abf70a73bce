// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// How many fixations weights need to find a sign in worlds held out from training: the figure by
// which learned weights are compared with uniform ones.
#include <vector>

#include "saccade/attention/pinhole_camera.hpp"
#include "saccade/config.hpp"
#include "saccade/fovea_pipeline.hpp"

namespace saccade {

struct FindingStats {
    double mean = 0;  // over the seeds, of each seed's mean over its views
    double std = 0;   // of the seeds' means (population)
    int seeds = 0;
    int views_per_seed = 0;
};

// fixations_to_find() with `weights` on views 0 … views_per_seed − 1 of the SignViews of each of
// `seeds`, a sign not found in max_fixations counted as max_fixations + 1. Throws saccade::Error
// without a seed or a view.
FindingStats fixations_to_find_over(FoveaPipeline& pipeline, const PinholeCamera& camera, const std::vector<unsigned>& seeds,
                                    int views_per_seed, int max_fixations, const TaskWeights& weights);

}  // namespace saccade
