#include "bench/bench_report.hpp"

#include <chrono>
#include <fstream>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "saccade/error.hpp"

namespace saccade::cli {

namespace {

std::string utc_now() { return fmt::format("{:%Y-%m-%d %H:%M UTC}", fmt::gmtime(std::chrono::system_clock::now())); }

std::string optional_text(const std::optional<double>& value, const char* format) {
    return value ? fmt::format(fmt::runtime(format), *value) : std::string("-");
}

}  // namespace

void print_table(const std::vector<TimingRow>& rows, const MachineInfo& machine, std::ostream& out) {
    out << fmt::format("# {}, {} cores, Vulkan: {} ({}), {}\n", machine.cpu, machine.cores, machine.vulkan_device,
                       machine.vulkan_driver.empty() ? "-" : machine.vulkan_driver, utc_now());
    constexpr auto line = "{:<34} {:<8} {:<10} {:>10} {:>10} {:>10} {:>6} {:>6} {:>8} {:>9}\n";
    out << fmt::format(line, "task", "backend", "size", "median_ms", "min_ms", "max_ms", "frames", "found", "vs_cpu",
                       "vs_vulkan");
    for (const TimingRow& r : rows)
        out << fmt::format(line, r.task, r.backend, r.size, fmt::format("{:.3f}", r.median_ms),
                           fmt::format("{:.3f}", r.min_ms), fmt::format("{:.3f}", r.max_ms), r.frames,
                           r.found_share ? fmt::format("{:.0f}%", 100 * *r.found_share) : std::string("-"),
                           optional_text(r.ratio_to_cpu, "{:.2f}x"), optional_text(r.ratio_to_vulkan, "{:.2f}x"));
}

void write_json(const std::vector<TimingRow>& rows, const MachineInfo& machine, const std::filesystem::path& file) {
    nlohmann::json report{{"machine",
                           {{"cpu", machine.cpu},
                            {"cores", machine.cores},
                            {"vulkan_device", machine.vulkan_device},
                            {"vulkan_driver", machine.vulkan_driver}}},
                          {"date", utc_now()},
                          {"rows", nlohmann::json::array()}};
    for (const TimingRow& r : rows) {
        nlohmann::json row{{"task", r.task},         {"backend", r.backend}, {"size", r.size},
                           {"median_ms", r.median_ms}, {"min_ms", r.min_ms},   {"max_ms", r.max_ms},
                           {"frames", r.frames}};
        if (r.found_share) row["found_share"] = *r.found_share;
        if (r.ratio_to_cpu) row["ratio_to_cpu"] = *r.ratio_to_cpu;
        if (r.ratio_to_vulkan) row["ratio_to_vulkan"] = *r.ratio_to_vulkan;
        report["rows"].push_back(std::move(row));
    }
    std::ofstream out(file);
    out << report.dump(2) << '\n';
    if (!out) throw Error("bench: cannot write " + file.string());
}

}  // namespace saccade::cli
