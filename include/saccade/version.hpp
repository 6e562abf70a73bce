// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Which saccade this is: the release version and the git commit it was built from, so that
// results from two builds (bench JSON, summary.json, bug reports) can be told apart.
#include <string_view>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// The release version, MAJOR.MINOR.PATCH (CMakeLists.txt's project version; CHANGELOG.md).
std::string_view version();
// The commit the library was built from: 12 hex digits, with "-dirty" when the working tree had
// changes; "unknown" when it was built outside a git checkout (from a source archive).
std::string_view git_commit();

}  // namespace saccade
