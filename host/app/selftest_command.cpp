// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/selftest_command.hpp"

#include <fstream>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/build_info.hpp"
#include "app/selftest_results.hpp"
#include "saccade/devices.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

struct SelftestOptions {
    std::string backend = "vulkan";
    int device = -1;
    std::string json_file;
    double tolerance_scale = 1;
};

void run_selftest(const SelftestOptions& options) {
    const DeviceInfo device = vulkan_device(options.device);  // no device usable: saccade::Error, exit status 2
    std::cout << fmt::format("{}\nCPU reference against Vulkan device {}: {} ({}, Vulkan {}), driver {}\n", version_text(),
                             device.index, device.name, device.type, device.api_version, device.driver);
    int failed = 0, total = 0;
    const nlohmann::ordered_json report = selftest_report(device, options.tolerance_scale, [&](const SelftestRow& row) {
        const PassResult& r = row.result;
        ++total;
        failed += r.passed() ? 0 : 1;
        std::cout << fmt::format("{:<9} {:<26} {:>7}  {:<20} max diff {:<9.2g} {} {:<7.0e} {}  (worst of {}: {})\n", row.model,
                                 row.name, fmt::format("{}x{}", row.size.width, row.size.height), r.pass, r.difference,
                                 r.passed() ? "<=" : "> ", r.tolerance, r.passed() ? "pass" : "FAIL", r.outputs, r.worst)
                  << std::flush;
    });
    std::cout << (failed ? fmt::format("selftest: {} of {} passes out of tolerance on {}\n", failed, total, device.name)
                         : fmt::format("selftest: all {} passes within tolerance on {}\n", total, device.name));
    const long messages = report["validation_messages"].get<long>();
    if (messages) std::cout << fmt::format("selftest: the validation layer reported {} problems (on stderr)\n", messages);
    if (!options.json_file.empty()) {
        std::ofstream out(options.json_file);
        out << report.dump(2) << '\n';
        if (!out) throw Error("selftest: cannot write " + options.json_file);
    }
    if (!report["passed"].get<bool>()) throw CLI::RuntimeError(1);  // exit status 1: a pass out of tolerance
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
