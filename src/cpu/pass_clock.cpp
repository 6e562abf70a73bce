// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/pass_clock.hpp"

#include <string>

namespace saccade::cpu {

void PassClock::finish(std::vector<PassTime>& times) {
    if (times.size() != itti_passes.size()) {
        times.clear();
        for (Pass pass : itti_passes) times.push_back({std::string(pass_name(pass)), 0});
    }
    for (std::size_t p = 0; p < itti_passes.size(); ++p) times[p].ms = ms_[p];
    ms_.fill(0);
}

}  // namespace saccade::cpu
