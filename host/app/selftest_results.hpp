// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// `saccade selftest`'s cases and lines: the checks of each case (src/conformance.hpp) gathered
// per pass, and the report of them all, which the program and the Python package give.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "conformance.hpp"
#include "saccade/devices.hpp"

namespace saccade::cli {

// A pass's outputs in one case: the worst of them against its tolerance.
struct PassResult {
    std::string pass, worst;  // the pass and its worst output
    double difference = 0, tolerance = 0;
    int outputs = 0;
    bool passed() const { return difference <= tolerance; }  // false for NaN too
};

// One result per pass, in the order the passes first appear. The worst output is the one furthest
// over (or least under) its tolerance; one that fails, NaN included, is worse than any that passes.
std::vector<PassResult> by_pass(const std::vector<PassCheck>& checks);

// One line of the report: a pass in one case (a model's configuration on a synthetic frame size).
struct SelftestRow {
    std::string model;  // "itti" or "goncalves"
    std::string name;   // what is special about the case: "default", "iterative N(.)", ...
    cv::Size size;
    PassResult result;
};

// Every case on `device` against the CPU reference, tolerances times tolerance_scale: the report
// that `saccade selftest --json` writes ({"saccade", "device", "tolerance_scale", "passed",
// "validation_messages", "results"}). on_row sees each row as it is measured.
nlohmann::ordered_json selftest_report(const DeviceInfo& device, double tolerance_scale,
                                       const std::function<void(const SelftestRow&)>& on_row = {});

}  // namespace saccade::cli
