// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// One row of `saccade bench`: a task's milliseconds per frame, summarised.
#include <optional>
#include <string>
#include <vector>

namespace saccade::cli {

struct TimingRow {
    std::string task;     // "maps", "search 1 target in FOA", "pass gabor", ...
    std::string backend;  // "cpu", "vulkan", "opencv" (peers and host-only work)
    std::string size;     // "640x480"
    double median_ms = 0, min_ms = 0, max_ms = 0;
    int frames = 0;
    // Detection rows: the share of frames in which something was found. A faster search that
    // finds nothing is no gain (DESIGN.md, Conventions).
    std::optional<double> found_share;
    // FOA rows: of the frames where the whole-image search for the same targets found something,
    // the share where this search did too (issue 16's target: at least 0.95).
    std::optional<double> found_where_whole_found;
    // Peer rows: this row's median over saccade's maps median on each backend.
    std::optional<double> ratio_to_cpu, ratio_to_vulkan;
    // Maps rows on the Vulkan backend: the stream's device memory (Pipeline::device_memory_bytes), MiB.
    std::optional<double> device_mib;
    // What sets the row apart from the others of its task, such as a shorter pyramid; empty: nothing.
    std::string note;
};

inline double mebibytes(double bytes) { return bytes / (1024.0 * 1024.0); }

// Throws saccade::Error for no samples: a row without frames would print as 0 ms.
TimingRow summarise(std::string task, std::string backend, std::string size, std::vector<double> ms);

}  // namespace saccade::cli
