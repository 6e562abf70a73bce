// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// saccade_soak: one soak run (tests/soak/soak.hpp), its memory figures in one line on stdout;
// exit status 1 when resident or device memory grew by more than --limit percent, 2 on an error.
#include <cmath>
#include <iostream>

#include <CLI/CLI.hpp>

#include "saccade/error.hpp"
#include "soak/soak.hpp"

int main(int argc, char** argv) {
    using namespace saccade;
    CLI::App app("Runs frames through the attention controller and reports its memory at the start and the end");
    soak::SoakOptions options;
    std::string source = "video", backend = "cpu";
    double limit_percent = 5;
    app.add_option("--source", source, "world (the simulated world) or video (--video, looped)")
        ->check(CLI::IsMember({"world", "video"}));
    app.add_option("--backend", backend, "cpu or vulkan")->check(CLI::IsMember({"cpu", "vulkan"}));
    app.add_option("--video", options.video, "the video of --source video");
    app.add_option("--frames", options.frames, "frames in all")->check(CLI::PositiveNumber);
    app.add_option("--warmup", options.warmup, "frames before the start sample");
    app.add_option("--resize-every", options.resize_every, "--source video: frames between size changes (0: never)");
    app.add_option("--limit", limit_percent, "the growth that fails, percent");
    CLI11_PARSE(app, argc, argv);
    options.source = source == "world" ? soak::Source::world : soak::Source::video;
    options.backend = parse_backend(backend);
    try {
        const soak::SoakResult result = soak::run(options);
        std::cout << soak::describe(options, result) << std::endl;
        const double worst = 100 * std::max(result.resident_growth(), result.device_growth());
        return worst > limit_percent ? 1 : 0;
    } catch (const Error& error) {
        std::cerr << "saccade_soak: " << error.what() << std::endl;
        return 2;
    }
}
