// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// `saccade demo --model goncalves --learn N | --policy FILE`: weights of S learned by Q-learning
// in the simulated world (sim/learning/), and how many fixations they need to find a sign in
// worlds held out from the training, against uniform weights.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "saccade/backend.hpp"
#include "saccade/config.hpp"

namespace saccade::cli {

struct LearningOptions {
    int episodes = 0;         // --learn N: train on N views; 0: load --policy
    std::string policy_file;  // --policy FILE
    int held_out = 10;        // --held-out S: worlds of seeds seed+1 … seed+S, 10 views each
};

struct LearnedWeights {
    TaskWeights weights;                // the policy's for the behaviour in BU_s
    std::string action;                 // the name of its profile
    nlohmann::ordered_json summary;     // policy, fixations_to_find {learned, uniform}
};

// Trains (saving the policy to OUT/policy.json) or loads the policy, and compares it with uniform
// weights (every w = 1) on the held-out worlds. Throws saccade::Error for a policy file that
// cannot be read or written.
LearnedWeights learned_weights(const LearningOptions& options, Profile behaviour, unsigned seed, const std::filesystem::path& out,
                               Backend backend, const PipelineOptions& pipeline_options);

}  // namespace saccade::cli
