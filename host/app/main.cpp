// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The `saccade` program: one CLI11 subcommand per job. Any failure is one line on stderr,
// "saccade: <message>", and exit status 2 (DESIGN.md, Conventions); `selftest` exits with 1 when
// it ran but a pass is out of tolerance.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/bench_command.hpp"
#include "app/build_info.hpp"
#include "app/demo_command.hpp"
#include "app/devices_command.hpp"
#include "app/cli_support.hpp"
#include "app/eval_command.hpp"
#include "app/run_command.hpp"
#include "app/saliency_command.hpp"
#include "app/selftest_command.hpp"

namespace {

constexpr int failure_status = 2;

// stdout carries the results (JSON lines): warnings and notices go to stderr.
void log_to_stderr() {
    auto logger = spdlog::stderr_color_mt("saccade");
    logger->set_pattern("%n: %l: %v");
    spdlog::set_default_logger(logger);
}

}  // namespace

int main(int argc, char** argv) {
    log_to_stderr();
    CLI::App app{"saccade: where a camera looks next (Itti-Koch saliency and Bayesian local surprise)."};
    app.require_subcommand(1);
    app.set_version_flag("--version", saccade::cli::version_text());
    // A bad option is one line too, as every other error (CLI11 would add "Run with --help ...").
    app.failure_message([](const CLI::App*, const CLI::Error& error) { return "saccade: " + saccade::cli::one_line(error.what()) + "\n"; });
    saccade::cli::add_saliency_command(app);
    saccade::cli::add_eval_command(app);
    saccade::cli::add_run_command(app);
    saccade::cli::add_demo_command(app);
    saccade::cli::add_devices_command(app);
    saccade::cli::add_bench_command(app);
    saccade::cli::add_selftest_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& error) {  // before ParseError, which it derives from
        return error.get_exit_code();  // a command that said why itself (selftest: a pass out of tolerance)
    } catch (const CLI::ParseError& error) {
        return app.exit(error) == 0 ? 0 : failure_status;  // --help is a ParseError with status 0
    } catch (const std::exception& error) {
        std::cerr << "saccade: " << saccade::cli::one_line(error.what()) << '\n';
        return failure_status;
    }
    return 0;
}
