// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <stdexcept>
#include <string>

#include "saccade/export.hpp"

namespace saccade SACCADE_EXPORT {

// The one exception the library throws. The message says what went wrong and where
// (a configuration key, a file, a frame); the program prints it as one line and exits with 2.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// The Vulkan device was lost (a driver reset, a GPU fault, a removed device): the Pipeline that
// saw it cannot go on, but a new one gets a fresh device; Backend::automatic continues on the CPU.
class DeviceLost : public Error {
public:
    using Error::Error;
};

}  // namespace saccade
