// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/pass_clock.hpp"

#include <string>

namespace saccade::cpu {

void PassClock::finish(std::vector<PassTime>& times) {
    if (times.size() != passes_.size()) {
        times.clear();
        for (Pass pass : passes_) times.push_back({std::string(pass_name(pass)), 0});
    }
    for (std::size_t p = 0; p < passes_.size(); ++p) times[p].ms = ms_[index(passes_[p])];
    ms_.fill(0);
}

}  // namespace saccade::cpu
