// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The batch's workers run the program's own `saccade saliency` run (host/app/saliency_run.hpp),
// its arguments parsed by the command's own option table, so that a batch writes what the
// program writes, byte for byte.
#include "saliency_batch.hpp"

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "app/frame_source.hpp"
#include "app/saliency_run.hpp"
#include "saccade/error.hpp"

namespace py = pybind11;

namespace saccade {
namespace {

// The command's option table, filling `options`.
struct SaliencyCommand {
    SaliencyCommand() { cli::add_saliency_options(app, options); }
    CLI::App app{"", "saccade saliency"};
    cli::SaliencyOptions options;
};

// `saccade saliency`'s arguments (without the program and command names), as the command reads them.
cli::SaliencyOptions parse_saliency_arguments(std::vector<std::string> arguments) {
    SaliencyCommand command;
    std::reverse(arguments.begin(), arguments.end());  // CLI11 takes them last first
    try {
        command.app.parse(arguments);
    } catch (const CLI::ParseError& error) {
        throw Error(error.what());
    }
    return command.options;
}

// What the batch needs of its arguments before it starts a task: the inputs (folders expanded) and
// their right images, checked as the command checks them, and the output folder.
py::dict plan_saliency(const std::vector<std::string>& arguments) {
    const cli::SaliencyOptions options = parse_saliency_arguments(arguments);
    const std::vector<std::string> inputs = cli::expand_folders(options.inputs), rights = cli::expand_folders(options.rights);
    cli::load_saliency_config(options, inputs.size(), rights.size());
    cli::MapWriter writer(options.out, options.outputs());
    for (const std::string& input : inputs) {
        if (cli::camera_index(input))
            throw Error(input + ": a camera has no end, so it cannot be a batch's task; run saccade saliency on it");
        try {
            writer.claim(input);
        } catch (const Error& error) {
            throw Error(input + ": " + error.what());
        }
    }
    py::dict plan;
    plan["inputs"] = inputs;
    plan["rights"] = rights;
    plan["out"] = options.out;
    plan["quiet"] = options.quiet;
    return plan;
}

// One worker thread's run: its pipeline is made once and writes one input after another, each
// into the folder the task names; an input's JSON lines come back as a list.
class SaliencyWorker {
public:
    explicit SaliencyWorker(const std::vector<std::string>& arguments)
        : options_(parse_saliency_arguments(arguments)),
          run_(options_, cli::load_saliency_config(options_, 1, options_.rights.empty() ? 0 : 1),
               [this](const std::string& line) { lines_.push_back(line); }) {}

    std::vector<std::string> process(const std::string& input, const std::string& right, const std::string& out) {
        lines_.clear();
        cli::MapWriter writer(out, options_.outputs());
        run_.process(writer, input, right, true);
        return std::move(lines_);
    }

private:
    cli::SaliencyOptions options_;
    std::vector<std::string> lines_;
    cli::SaliencyRun run_;
};

}  // namespace

void bind_saliency_batch(py::module_& m) {
    m.def("saliency_help", [] { return SaliencyCommand().app.help(); });
    m.def("saliency_plan", &plan_saliency, py::arg("arguments"));
    py::class_<SaliencyWorker>(m, "SaliencyWorker")
        .def(py::init<const std::vector<std::string>&>(), py::arg("arguments"))
        .def("process", &SaliencyWorker::process, py::arg("input"), py::arg("right"), py::arg("out"),
             py::call_guard<py::gil_scoped_release>());
}

}  // namespace saccade
