// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/selftest_command.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/build_info.hpp"
#include "conformance.hpp"
#include "app/selftest_results.hpp"
#include "saccade/devices.hpp"
#include "saccade/error.hpp"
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

struct SelftestOptions {
    std::string backend = "vulkan";
    int device = -1;
    std::string json_file;
    double tolerance_scale = 1;
};

// JSON has no NaN or infinity (nlohmann would write null): those differences are written as text.
nlohmann::ordered_json json_number(double value) {
    return std::isfinite(value) ? nlohmann::ordered_json(value) : nlohmann::ordered_json(fmt::format("{}", value));
}

void run_selftest(const SelftestOptions& options) {
    const DeviceInfo device = vulkan_device(options.device);  // no device usable: saccade::Error, exit status 2
    std::cout << fmt::format("{}\nCPU reference against Vulkan device {}: {} ({}, Vulkan {}), driver {}\n", version_text(),
                             device.index, device.name, device.type, device.api_version, device.driver);
    nlohmann::ordered_json results = nlohmann::ordered_json::array();
    int failed = 0, total = 0;
    for (const SelftestCase& c : selftest_cases()) {
        const std::string size = fmt::format("{}x{}", c.size.width, c.size.height);
        std::vector<PassCheck> checks = c.run(c.size, device.index);
        for (PassCheck& check : checks) check.tolerance *= options.tolerance_scale;
        for (const PassResult& r : by_pass(checks)) {
            ++total;
            failed += r.passed() ? 0 : 1;
            std::cout << fmt::format("{:<9} {:<26} {:>7}  {:<20} max diff {:<9.2g} {} {:<7.0e} {}  (worst of {}: {})\n", c.model,
                                     c.name, size, r.pass, r.difference, r.passed() ? "<=" : "> ", r.tolerance,
                                     r.passed() ? "pass" : "FAIL", r.outputs, r.worst)
                      << std::flush;
            results.push_back({{"model", c.model}, {"case", c.name}, {"size", {c.size.width, c.size.height}},
                               {"pass", r.pass}, {"difference", json_number(r.difference)}, {"tolerance", r.tolerance},
                               {"passed", r.passed()}, {"outputs", r.outputs}, {"worst", r.worst}});
        }
    }
    std::cout << (failed ? fmt::format("selftest: {} of {} passes out of tolerance on {}\n", failed, total, device.name)
                         : fmt::format("selftest: all {} passes within tolerance on {}\n", total, device.name));
    // With SACCADE_VK_VALIDATION=1 the Khronos layer checks every call: a message is a failure too.
    const long messages = vulkan::validation_message_count();
    if (messages) std::cout << fmt::format("selftest: the validation layer reported {} problems (on stderr)\n", messages);
    if (!options.json_file.empty()) {
        const nlohmann::ordered_json report{{"saccade", build_json()},
                                            {"device",
                                             {{"index", device.index},
                                              {"name", device.name},
                                              {"type", device.type},
                                              {"driver", device.driver},
                                              {"api_version", device.api_version}}},
                                            {"tolerance_scale", options.tolerance_scale},
                                            {"passed", failed == 0 && messages == 0},
                                            {"validation_messages", messages},
                                            {"results", results}};
        std::ofstream out(options.json_file);
        out << report.dump(2) << '\n';
        if (!out) throw Error("selftest: cannot write " + options.json_file);
    }
    if (failed || messages) throw CLI::RuntimeError(1);  // exit status 1: a pass out of tolerance
}

}  // namespace

void add_selftest_command(CLI::App& app) {
    auto options = std::make_shared<SelftestOptions>();
    CLI::App* command = app.add_subcommand(
        "selftest", "Check every pass of both models on this machine's Vulkan device against the CPU reference");
    command->add_option("--backend", options->backend, "The backend compared with the CPU reference")
        ->check(CLI::IsMember({"vulkan"}))
        ->default_val("vulkan");
    command->add_option("--device", options->device, "Vulkan device index (see `saccade devices`); default: SACCADE_VK_DEVICE, else the preferred device")
        ->check(CLI::NonNegativeNumber);
    command->add_option("--json", options->json_file, "Also write the results, with the device and the build, to FILE as JSON")
        ->type_name("FILE");
    command->add_option("--tolerance-scale", options->tolerance_scale,
                        "Multiply every tolerance by X > 0: below 1 shows how much margin each pass has")
        ->type_name("X")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    command->footer("Synthetic frames of 640x480, 641x479, 333x257 and 200x150; each pass judged alone on the device's own "
                    "inputs, with the tolerances of the conformance tests. Exit status 0: every pass within tolerance; "
                    "1: some pass out of it; 2: no usable Vulkan device (or another error). Attach the output to a bug report.");
    command->callback([options] { run_selftest(*options); });
}

}  // namespace saccade::cli
