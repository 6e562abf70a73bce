// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The results of `saccade bench`: a table for people, JSON for scripts.
#include <filesystem>
#include <ostream>
#include <vector>

#include "bench/command/machine_info.hpp"
#include "bench/command/memory_rows.hpp"
#include "bench/command/timing_row.hpp"

namespace saccade::cli {

struct BenchResults {
    std::vector<TimingRow> rows;
    std::vector<MemoryRow> memory;
};

// The timing rows, then the memory rows as a second table.
void print_table(const BenchResults& results, const MachineInfo& machine, std::ostream& out);
// {"machine": {...}, "date": ..., "rows": [...], "memory": [...]}; throws saccade::Error when the
// file cannot be written.
void write_json(const BenchResults& results, const MachineInfo& machine, const std::filesystem::path& file);

}  // namespace saccade::cli
