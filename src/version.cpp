// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/version.hpp"

// SACCADE_VERSION: CMakeLists.txt's project(VERSION), set on this file by src/CMakeLists.txt.
std::string_view saccade::version() { return SACCADE_VERSION; }
