// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/learning/weight_policy.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <random>

#include <nlohmann/json.hpp>

#include "saccade/attention/fovea_attention.hpp"
#include "saccade/error.hpp"

namespace saccade {

namespace {

using json = nlohmann::ordered_json;

json to_json(const TaskWeights& w) {
    json j;
    for (const auto& [name, member] : task_weight_names) j[std::string(name)] = w.*member;
    return j;
}

TaskWeights weights_from(const json& j) {
    TaskWeights w;
    for (const auto& [name, member] : task_weight_names) {
        const std::string key(name);
        w.*member = j.at(key).get<float>();
        if (!(w.*member >= 0)) throw Error("weight " + key + " is negative");
    }
    return w;
}

constexpr std::array<State, 4> all_states{State::BU_e, State::BU_s, State::TD_s, State::TD_o};

std::size_t index(Profile task, State state, int action, std::size_t actions) {
    return (static_cast<std::size_t>(task) * all_states.size() + static_cast<std::size_t>(state)) * actions + action;
}

}  // namespace

std::vector<WeightAction> default_actions(const GoncalvesConfig& config) {
    std::vector<WeightAction> actions;
    for (const Profile p : all_profiles) actions.push_back({to_string(p), config.profiles[p]});
    const TaskWeights& search = config.profiles.search;
    for (const auto& [name, feature] : std::initializer_list<std::pair<const char*, float TaskWeights::*>>{
             {"I0", &TaskWeights::I0}, {"I1", &TaskWeights::I1}, {"I2", &TaskWeights::I2}, {"M", &TaskWeights::M}}) {
        TaskWeights only = search;
        only.I0 = only.I1 = only.I2 = only.M = 0;
        only.*feature = search.*feature;
        actions.push_back({std::string("search ") + name + " only", only});
    }
    return actions;
}

WeightPolicy::WeightPolicy(std::vector<WeightAction> actions) : actions_(std::move(actions)) {
    if (actions_.empty()) throw Error("WeightPolicy: at least one action expected");
    q_.assign(all_profiles.size() * all_states.size() * actions_.size(), 0.0);
}

double& WeightPolicy::q(Profile task, State state, int action) { return q_[index(task, state, action, actions_.size())]; }
double WeightPolicy::q(Profile task, State state, int action) const { return q_[index(task, state, action, actions_.size())]; }

int WeightPolicy::best(Profile task, State state) const {
    const auto first = q_.begin() + static_cast<std::ptrdiff_t>(index(task, state, 0, actions_.size()));
    return static_cast<int>(std::max_element(first, first + static_cast<std::ptrdiff_t>(actions_.size())) - first);
}

void WeightPolicy::save(const std::filesystem::path& path) const {
    json j;
    j["actions"] = json::array();
    for (const WeightAction& a : actions_) j["actions"].push_back({{"name", a.name}, {"weights", to_json(a.weights)}});
    for (const Profile task : all_profiles) {
        for (const State state : all_states) {
            json row = json::array();
            for (std::size_t a = 0; a < actions_.size(); ++a) row.push_back(q(task, state, static_cast<int>(a)));
            j["q"][to_string(task)][to_string(state)] = row;
        }
    }
    std::ofstream out(path);
    out << j.dump(2) << "\n";
    if (!out) throw Error(path.string() + ": cannot write the weight policy");
}

WeightPolicy WeightPolicy::load(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw Error(path.string() + ": no such weight policy file");
    try {
        const json j = json::parse(in);
        std::vector<WeightAction> actions;
        for (const json& a : j.at("actions")) actions.push_back({a.at("name").get<std::string>(), weights_from(a.at("weights"))});
        WeightPolicy policy(std::move(actions));
        for (const Profile task : all_profiles)
            for (const State state : all_states) {
                const json& row = j.at("q").at(to_string(task)).at(to_string(state));
                if (row.size() != policy.actions_.size())
                    throw Error("q." + to_string(task) + "." + to_string(state) + " has " + std::to_string(row.size()) + " values for " +
                                std::to_string(policy.actions_.size()) + " actions");
                for (std::size_t a = 0; a < policy.actions_.size(); ++a) policy.q(task, state, static_cast<int>(a)) = row[a].get<double>();
            }
        return policy;
    } catch (const Error& e) {
        throw Error(path.string() + ": " + e.what());
    } catch (const json::exception& e) {
        throw Error(path.string() + ": not a weight policy (" + e.what() + ")");
    }
}

int fixations_to_find(FoveaPipeline& pipeline, const SignView& view, int max_fixations,
                      const std::function<const TaskWeights&(int fixation)>& choose,
                      const std::function<void(int fixation, bool hit)>& observe) {
    pipeline.reset();
    FoveaAttention attention(pipeline.config().goncalves);
    pipeline.process(view.previous, attention.inputs(choose(0)));  // the frame difference of the first fixation
    for (int fixation = 0; fixation < max_fixations; ++fixation) {
        const FoveaFixation f = attention.attend(pipeline.process(view.frame, attention.inputs(choose(fixation))));
        const bool hit = std::ranges::any_of(view.signs, [&](const cv::Rect& box) { return box.contains(f.position); });
        if (observe) observe(fixation, hit);
        if (hit) return fixation + 1;
    }
    return max_fixations + 1;
}

WeightPolicy learn_weights(FoveaPipeline& pipeline, SignViews& views, Profile task, std::vector<WeightAction> actions,
                           const QLearningConfig& config) {
    WeightPolicy policy(std::move(actions));
    const int n = static_cast<int>(policy.actions().size());
    std::mt19937 random(config.seed);
    std::uniform_real_distribution<double> coin(0.0, 1.0);
    std::uniform_int_distribution<int> any(0, n - 1);
    std::vector<int> updates(n, 0);
    for (int episode = 0; episode < config.episodes; ++episode) {
        const double epsilon = 1.0 - static_cast<double>(episode) / config.episodes;
        const int a = coin(random) < epsilon ? any(random) : policy.best(task, State::BU_s);
        const TaskWeights& weights = policy.actions()[a].weights;
        const int fixations = fixations_to_find(pipeline, views.view(static_cast<unsigned>(episode)), config.max_fixations,
                                                [&](int) -> const TaskWeights& { return weights; });
        const bool found = fixations <= config.max_fixations;
        const double reward = (found ? 1.0 : 0.0) - config.step_cost * (found ? fixations - 1 : config.max_fixations);
        // Q(s, a) ← Q(s, a) + α [r + γ max_a′ Q(s′, a′) − Q(s, a)], s′ terminal: max Q(s′) = 0.
        double& q = policy.q(task, State::BU_s, a);
        q += std::max(config.alpha, 1.0 / ++updates[a]) * (reward - q);
    }
    return policy;
}

}  // namespace saccade
