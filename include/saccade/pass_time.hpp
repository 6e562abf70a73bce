// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <string>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// The time of one pass of the pass table for the last frame: device time from timestamp queries
// on the Vulkan backend, wall time on the CPU backend (where passes share a parallel region, its
// time split between them by their share of the threads' time).
struct PassTime {
    std::string pass;  // the pass table's name: "channels", "pyr_down", ...
    double ms = 0;
};

}  // namespace saccade
