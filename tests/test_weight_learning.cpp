// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Q-learning of the weight profiles in the simulated world: on a fixed seed the learned policy
// finds the signs in fewer fixations than uniform weights, and it survives a file round trip.
#include <chrono>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <gtest/gtest.h>

#include "sim/learning/weight_policy.hpp"
#include "goncalves_test_support.hpp"
#include "saccade/saccade.hpp"

namespace saccade {
namespace {

constexpr int training_views = QLearningConfig{}.episodes, test_views = 100, first_test_view = 1000;

using test::goncalves_config;


double mean_fixations(FoveaPipeline& pipeline, SignViews& views, int max_fixations,
                      const std::function<const TaskWeights&(int)>& choose) {
    double total = 0;
    for (int i = 0; i < test_views; ++i)
        total += fixations_to_find(pipeline, views.view(static_cast<unsigned>(first_test_view + i)), max_fixations, choose);
    return total / test_views;
}

class WeightLearning : public testing::Test {
protected:
    static void SetUpTestSuite() {
        const auto start = std::chrono::steady_clock::now();
        FoveaPipeline pipeline(goncalves_config());
        SignViews views(1, learning_camera());
        const QLearningConfig config{.episodes = training_views};
        policy_ = new WeightPolicy(learn_weights(pipeline, views, Profile::search, default_actions(GoncalvesConfig{}), config));
        std::cout << "trained on " << training_views << " views in "
                  << std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() << " s\n";
    }
    static void TearDownTestSuite() { delete policy_; }
    static WeightPolicy* policy_;
};

WeightPolicy* WeightLearning::policy_ = nullptr;

TEST_F(WeightLearning, LearnedWeightsFindTheSignsInFewerFixationsThanUniformWeights) {
    FoveaPipeline pipeline(goncalves_config());
    SignViews views(1, learning_camera());
    const int max_fixations = QLearningConfig{}.max_fixations;
    const TaskWeights uniform{1, 1, 1, 1, 1, 1, 1, 1, 1};
    const double learned = mean_fixations(pipeline, views, max_fixations, [&](int f) -> const TaskWeights& {
        (void)f;
        return policy_->weights(Profile::search, State::BU_s);
    });
    const double plain = mean_fixations(pipeline, views, max_fixations, [&](int) -> const TaskWeights& { return uniform; });
    for (int a = 0; a < static_cast<int>(policy_->actions().size()); ++a)
        std::cout << "Q(search, BU_s, " << policy_->actions()[a].name << ") = " << policy_->q(Profile::search, State::BU_s, a) << "\n";
    std::cout << "learned profile for search in BU_s: " << policy_->actions()[policy_->best(Profile::search, State::BU_s)].name << "\n";
    std::cout << "mean fixations to a sign over " << test_views << " new views: learned " << learned << ", uniform " << plain
              << " (" << max_fixations + 1 << " counted for a sign not found)\n";
    EXPECT_LT(learned, plain);
}

// Without training: Q values that differ everywhere, so that a value in the wrong place shows.
TEST(WeightPolicyFile, ThePolicySurvivesAFileRoundTrip) {
    WeightPolicy policy(default_actions(GoncalvesConfig{}));
    const int actions = static_cast<int>(policy.actions().size());
    double value = 0.5;
    for (const Profile task : all_profiles)
        for (const State s : {State::BU_e, State::BU_s, State::TD_s, State::TD_o})
            for (int a = 0; a < actions; ++a) policy.q(task, s, (a * 3 + static_cast<int>(task)) % actions) = value += 0.25;
    const auto path = std::filesystem::path(testing::TempDir()) / (std::to_string(getpid()) + "_policy.json");
    policy.save(path);
    const WeightPolicy loaded = WeightPolicy::load(path);
    ASSERT_EQ(loaded.actions().size(), policy.actions().size());
    for (const Profile task : all_profiles)
        for (const State s : {State::BU_e, State::BU_s, State::TD_s, State::TD_o}) {
            EXPECT_EQ(loaded.best(task, s), policy.best(task, s));
            for (int a = 0; a < actions; ++a) EXPECT_EQ(loaded.q(task, s, a), policy.q(task, s, a));
        }
    EXPECT_EQ(loaded.actions()[5].name, "search I1 only");
    EXPECT_EQ(loaded.weights(Profile::reach, State::BU_s).P, policy.weights(Profile::reach, State::BU_s).P);
    std::ofstream(path) << "{\"actions\": []}";
    EXPECT_THROW(WeightPolicy::load(path), Error);
    std::ofstream(path) << "not json";
    EXPECT_THROW(WeightPolicy::load(path), Error);
    std::filesystem::remove(path);
    EXPECT_THROW(WeightPolicy::load(path), Error);
}

}  // namespace
}  // namespace saccade
