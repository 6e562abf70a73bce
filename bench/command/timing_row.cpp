// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/timing_row.hpp"

#include <algorithm>

#include "saccade/error.hpp"

namespace saccade::cli {

TimingRow summarise(std::string task, std::string backend, std::string size, std::vector<double> ms) {
    if (ms.empty()) throw Error("bench: no frames were timed for '" + task + "'");
    std::ranges::sort(ms);
    const std::size_t n = ms.size();
    const double median = n % 2 == 1 ? ms[n / 2] : (ms[n / 2 - 1] + ms[n / 2]) / 2;
    return {.task = std::move(task), .backend = std::move(backend), .size = std::move(size),
            .median_ms = median, .min_ms = ms.front(), .max_ms = ms.back(), .frames = static_cast<int>(n)};
}

}  // namespace saccade::cli
