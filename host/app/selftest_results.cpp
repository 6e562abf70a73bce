// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/selftest_results.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "app/build_info.hpp"
#include "vulkan/context.hpp"

namespace saccade::cli {

namespace {

// One configuration on one frame size; its checks come from src/conformance.hpp, as the tests'.
struct SelftestCase {
    std::string model;  // "itti" or "goncalves"
    std::string name;   // what is special about the case: "default", "iterative N(·)", ...
    cv::Size size;
    std::function<std::vector<PassCheck>(cv::Size size, int device)> run;
};

Config with_memory(SurpriseMemory memory) {
    Config config;
    config.surprise.memory = memory;
    return config;
}

std::vector<PassCheck> surprise_over_frames(const Config& config, cv::Size size, int device) {
    std::vector<cv::Mat> frames;
    for (int t = 0; t < 4; ++t) frames.push_back(synthetic_frame(size, 2 * t));  // the objects move
    return check_surprise(config, frames, device);
}

// Sizes: the usual camera frame, odd sizes on both sides (levels that do not halve evenly) and a
// small frame whose scales move an octave down (feature_maps.adapt).
std::vector<SelftestCase> selftest_cases() {
    std::vector<SelftestCase> cases;
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(641, 479), cv::Size(333, 257), cv::Size(200, 150)})
        cases.push_back({"itti", "default", size, [](cv::Size s, int device) { return check_itti_passes(Config{}, synthetic_frame(s), device); }});
    cases.push_back({"itti", "iterative N(.)", {333, 257}, [](cv::Size s, int device) {
                         Config config;
                         config.normalize.method = NormalizeMethod::iterative;
                         return check_itti_passes(config, synthetic_frame(s), device);
                     }});
    for (const SurpriseMemory memory : {SurpriseMemory::accumulate, SurpriseMemory::paper})
        cases.push_back({"itti", "surprise memory " + to_string(memory), {333, 257}, [memory](cv::Size s, int device) {
                             return surprise_over_frames(with_memory(memory), s, device);
                         }});
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(333, 257)})
        cases.push_back({"goncalves", "default", size, [](cv::Size s, int device) {
                             Config config;
                             config.model = Model::goncalves;
                             return FoveaConformance(config, synthetic_frame(s), device).check_all();
                         }});
    return cases;
}

// JSON has no NaN or infinity (nlohmann would write null): those differences are written as text.
nlohmann::ordered_json json_number(double value) {
    return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(fmt::format("{}", value));
}

}  // namespace

std::vector<PassResult> by_pass(const std::vector<PassCheck>& checks) {
    std::vector<PassResult> results;
    for (const PassCheck& check : checks) {
        auto result = std::ranges::find(results, check.pass, &PassResult::pass);
        if (result == results.end()) {
            results.push_back({.pass = check.pass, .worst = check.what, .difference = check.difference, .tolerance = check.tolerance});
            result = results.end() - 1;
        }
        ++result->outputs;
        const bool worse = (!check.passed() && result->passed()) ||
                           check.difference / check.tolerance > result->difference / result->tolerance;
        if (worse) {
            result->worst = check.what;
            result->difference = check.difference;
            result->tolerance = check.tolerance;
        }
    }
    return results;
}

nlohmann::ordered_json selftest_report(const DeviceInfo& device, double tolerance_scale,
                                       const std::function<void(const SelftestRow&)>& on_row) {
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    bool passed = true;
    for (const SelftestCase& c : selftest_cases()) {
        std::vector<PassCheck> checks = c.run(c.size, device.index);
        for (PassCheck& check : checks) check.tolerance *= tolerance_scale;
        for (const PassResult& r : by_pass(checks)) {
            passed = passed && r.passed();
            if (on_row) on_row({c.model, c.name, c.size, r});
            results.push_back({{"model", c.model}, {"case", c.name}, {"size", {c.size.width, c.size.height}},
                               {"pass", r.pass}, {"difference", json_number(r.difference)}, {"tolerance", r.tolerance},
                               {"passed", r.passed()}, {"outputs", r.outputs}, {"worst", r.worst}});
        }
    }
    // With SACCADE_VK_VALIDATION=1 the Khronos layer checks every call: a message is a failure too.
    const long messages = vulkan::validation_message_count();
    return {{"saccade", build_json()},
            {"device",
             {{"index", device.index},
              {"name", device.name},
              {"type", device.type},
              {"driver", device.driver},
              {"api_version", device.api_version}}},
            {"tolerance_scale", tolerance_scale},
            {"passed", passed && messages == 0},
            {"validation_messages", messages},
            {"results", results}};
}

}  // namespace saccade::cli
