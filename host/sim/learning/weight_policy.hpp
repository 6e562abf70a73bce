// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Learning the weights of S, as Gonçalves proposes (Sec. 4–5): Q-learning over (task, state)
// whose actions are weight profiles, rewarded for attending a task-relevant region. The state is
// the attention state of the main paper's machine (BU_e, BU_s, TD_s, TD_o): a search for a
// target runs in BU_s and ends, when a fixation finds it, in TD_s (bt).
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "sim/learning/sign_views.hpp"
#include "saccade/config.hpp"
#include "saccade/fovea_pipeline.hpp"
#include "saccade/attention/state_machine.hpp"

namespace saccade {

struct WeightAction {
    std::string name;
    TaskWeights weights;
};
// The paper's four profiles and four that single out one feature (the search profile with only
// I^(0), I^(1), I^(2) or M among the features).
std::vector<WeightAction> default_actions(const GoncalvesConfig& config);

// Each search is one decision: in BU_s the policy picks a profile, the search fixates with it
// until a fixation lands in a sign (bt: the terminal state TD_s) or max_fixations are made, and
// the reward is 1 for the sign found less step_cost for every fixation that missed.
struct QLearningConfig {
    int episodes = 300;        // views of the training world
    int max_fixations = 6;     // per search
    double step_cost = 1.0;    // per fixation that misses
    // Learning rate of the n-th update of an action: max(alpha, 1/n). The default 0 makes Q the
    // running mean of the action's rewards, which a world that does not change needs: a
    // constant rate weighs the last few searches, and the views differ more than the profiles.
    double alpha = 0.0;
    // Exploration: a random action with probability ε, falling linearly from 1 at the first
    // episode to 0 at the last, so that every profile is tried before the policy settles.
    unsigned seed = 1;
};

class WeightPolicy {
public:
    explicit WeightPolicy(std::vector<WeightAction> actions);

    double& q(Profile task, State state, int action);
    double q(Profile task, State state, int action) const;
    int best(Profile task, State state) const;  // the greedy action; the first of equal ones
    const TaskWeights& weights(Profile task, State state) const { return actions_[best(task, state)].weights; }
    const std::vector<WeightAction>& actions() const { return actions_; }

    // JSON: the actions with their weights and Q per task, state and action. load() throws
    // saccade::Error naming the file and what is missing or wrong.
    void save(const std::filesystem::path& path) const;
    static WeightPolicy load(const std::filesystem::path& path);

private:
    std::vector<WeightAction> actions_;
    std::vector<double> q_;  // [task][state][action]
};

// Attends `view` (its previous frame first, for the motion) with the weights `choose(fixation)`
// for each fixation until one lands in a sign;
// the number of fixations made, or max_fixations + 1 when none did. `observe(fixation, hit)`
// after each. Restarts the pipeline's frame difference: each view is a scene of its own.
int fixations_to_find(FoveaPipeline& pipeline, const SignView& view, int max_fixations,
                      const std::function<const TaskWeights&(int fixation)>& choose,
                      const std::function<void(int fixation, bool hit)>& observe = {});

// Trains a policy for `task` in BU_s on views 0 … episodes − 1 of `views`.
WeightPolicy learn_weights(FoveaPipeline& pipeline, SignViews& views, Profile task, std::vector<WeightAction> actions,
                           const QLearningConfig& config);

}  // namespace saccade
