// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/bench_report.hpp"

#include <chrono>
#include <fstream>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/build_info.hpp"
#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

std::string utc_now() { return fmt::format("{:%Y-%m-%d %H:%M UTC}", fmt::gmtime(std::chrono::system_clock::now())); }

std::string optional_text(const std::optional<double>& value, const char* format) {
    return value ? fmt::format(fmt::runtime(format), *value) : std::string("-");
}

// The row's note, and for an FOA search how much of what the whole image showed it found.
std::string note(const TimingRow& r) {
    std::string text = r.note;
    if (r.found_where_whole_found)
        text += (text.empty() ? "" : "; ") + fmt::format("found in {:.0f}% of the whole image's finds", 100 * *r.found_where_whole_found);
    return text.empty() ? "" : "  " + text;
}

}  // namespace

void print_table(const BenchResults& results, const MachineInfo& machine, std::ostream& out) {
    out << fmt::format("# {}, {} cores, Vulkan: {} ({}), {}\n", machine.cpu, machine.cores, machine.vulkan_device,
                       machine.vulkan_driver.empty() ? "-" : machine.vulkan_driver, utc_now());
    constexpr auto line = "{:<34} {:<8} {:<10} {:>10} {:>10} {:>10} {:>6} {:>6} {:>8} {:>9} {:>10}{}\n";
    out << fmt::format(line, "task", "backend", "size", "median_ms", "min_ms", "max_ms", "frames", "found", "vs_cpu",
                       "vs_vulkan", "device_MiB", "  note");
    for (const TimingRow& r : results.rows)
        out << fmt::format(line, r.task, r.backend, r.size, fmt::format("{:.3f}", r.median_ms),
                           fmt::format("{:.3f}", r.min_ms), fmt::format("{:.3f}", r.max_ms), r.frames,
                           r.found_share ? fmt::format("{:.0f}%", 100 * *r.found_share) : std::string("-"),
                           optional_text(r.ratio_to_cpu, "{:.2f}x"), optional_text(r.ratio_to_vulkan, "{:.2f}x"),
                           optional_text(r.device_mib, "{:.1f}"), note(r));
    if (results.memory.empty()) return;
    constexpr auto memory_line = "{:<40} {:<8} {:<10} {:>6} {:>8} {:>9} {:>10} {:>10}\n";
    out << '\n'
        << fmt::format(memory_line, "memory", "backend", "size", "frames", "rss_MiB", "peak_MiB", "stream_MiB", "device_MiB");
    for (const MemoryRow& m : results.memory)
        out << fmt::format(memory_line, m.task, m.backend, m.size, m.frames, fmt::format("{:.1f}", m.rss_mib),
                           fmt::format("{:.1f}", m.peak_rss_mib), fmt::format("{:.1f}", m.stream_rss_mib),
                           fmt::format("{:.1f}", m.device_mib));
}

void write_json(const BenchResults& results, const MachineInfo& machine, const std::filesystem::path& file) {
    nlohmann::json report{{"saccade", build_json()},
                          {"machine",
                           {{"cpu", machine.cpu},
                            {"cores", machine.cores},
                            {"vulkan_device", machine.vulkan_device},
                            {"vulkan_driver", machine.vulkan_driver}}},
                          {"date", utc_now()},
                          {"rows", nlohmann::json::array()},
                          {"memory", nlohmann::json::array()}};
    for (const TimingRow& r : results.rows) {
        nlohmann::json row{{"task", r.task},         {"backend", r.backend}, {"size", r.size},
                           {"median_ms", r.median_ms}, {"min_ms", r.min_ms},   {"max_ms", r.max_ms},
                           {"frames", r.frames}};
        if (r.found_share) row["found_share"] = *r.found_share;
        if (r.found_where_whole_found) row["found_where_whole_found"] = *r.found_where_whole_found;
        if (r.ratio_to_cpu) row["ratio_to_cpu"] = *r.ratio_to_cpu;
        if (r.ratio_to_vulkan) row["ratio_to_vulkan"] = *r.ratio_to_vulkan;
        if (r.device_mib) row["device_mib"] = *r.device_mib;
        if (!r.note.empty()) row["note"] = r.note;
        report["rows"].push_back(std::move(row));
    }
    for (const MemoryRow& m : results.memory)
        report["memory"].push_back({{"task", m.task},
                                    {"backend", m.backend},
                                    {"size", m.size},
                                    {"frames", m.frames},
                                    {"rss_mib", m.rss_mib},
                                    {"peak_rss_mib", m.peak_rss_mib},
                                    {"stream_rss_mib", m.stream_rss_mib},
                                    {"device_mib", m.device_mib}});
    std::ofstream out(file);
    out << report.dump(2) << '\n';
    if (!out) throw Error("bench: cannot write " + file.string());
}

}  // namespace saccade::cli
