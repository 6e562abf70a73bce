// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "app/build_info.hpp"

#include "saccade/version.hpp"

namespace saccade::cli {

std::string version_text() {
    return "saccade " + std::string(version()) + " (commit " + std::string(git_commit()) + ")";
}

nlohmann::ordered_json build_json() {
    return {{"version", std::string(version())}, {"commit", std::string(git_commit())}};
}

}  // namespace saccade::cli
