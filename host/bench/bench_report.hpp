#pragma once
// The results of `saccade bench`: a table for people, JSON for scripts.
#include <filesystem>
#include <ostream>
#include <vector>

#include "bench/machine_info.hpp"
#include "bench/timing_row.hpp"

namespace saccade::cli {

void print_table(const std::vector<TimingRow>& rows, const MachineInfo& machine, std::ostream& out);
// {"machine": {...}, "date": ..., "rows": [...]}; throws saccade::Error when the file cannot be written.
void write_json(const std::vector<TimingRow>& rows, const MachineInfo& machine, const std::filesystem::path& file);

}  // namespace saccade::cli
