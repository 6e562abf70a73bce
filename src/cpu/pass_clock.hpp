// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The wall time of each pass of the pass table on the CPU backend, for Maps::pass_times as the
// Vulkan backend's timestamps give them, so that the slowest pass is visible on both backends.
// The CPU engine runs some passes side by side in one parallel region (Gabor beside the colour
// maps' center–surround and N(·)): such a region's wall time is split between its passes in
// proportion to the time their jobs took on the pool's threads, so that the passes' times still
// add up to the frame's. Each job has its own slot: no locking, and nothing is allocated per frame.
#include <array>
#include <chrono>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "pass_table.hpp"
#include "saccade/maps.hpp"

namespace saccade::cpu {

class PassClock {
public:
    // The passes of one model (itti_passes, goncalves_passes), in the order of Maps::pass_times.
    explicit PassClock(std::span<const Pass> passes) : passes_(passes) {}

    // Slots for the jobs of the largest parallel region; once per frame size.
    void resize_jobs(std::size_t jobs) { job_ms_.assign(jobs, {}); }

    // Outside a parallel region: the wall time of work() goes to `pass`.
    template <class F>
    void time(Pass pass, F&& work) {
        ms_[index(pass)] += elapsed_ms(std::forward<F>(work));
    }

    // Job `job` of a parallel region: the time of work() on its thread counts as `pass`'s share of
    // the region.
    template <class F>
    void time_job(std::size_t job, Pass pass, F&& work) {
        job_ms_[job][index(pass)] += elapsed_ms(std::forward<F>(work));
    }

    // A parallel region whose jobs call time_job: its wall time is split between their passes.
    template <class F>
    void time_region(F&& region) {
        const double wall = elapsed_ms(std::forward<F>(region));
        std::array<double, pass_count> share{};
        double total = 0;
        for (auto& job : job_ms_)
            for (std::size_t p = 0; p < share.size(); ++p) {
                share[p] += job[p];
                total += job[p];
                job[p] = 0;
            }
        if (total > 0)
            for (std::size_t p = 0; p < share.size(); ++p) ms_[p] += wall * share[p] / total;
    }

    // The frame's times into `times`, in pass-table order (the names are written once), and the
    // clock back to zero for the next frame.
    void finish(std::vector<PassTime>& times);

private:
    static std::size_t index(Pass pass) { return static_cast<std::size_t>(pass); }

    template <class F>
    static double elapsed_ms(F&& work) {
        const auto start = std::chrono::steady_clock::now();
        std::forward<F>(work)();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

    std::span<const Pass> passes_;
    std::array<double, pass_count> ms_{};
    std::vector<std::array<double, pass_count>> job_ms_;
};

}  // namespace saccade::cpu
