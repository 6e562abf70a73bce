// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the goncalves model's tests share: its configuration and the message of an expected error.
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "saccade/config.hpp"
#include "saccade/error.hpp"

namespace saccade::test {

inline Config goncalves_config() {
    Config config;
    config.model = Model::goncalves;
    return config;
}

// The message of the saccade::Error that `action` throws; a test failure if it throws none.
inline std::string error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no saccade::Error was thrown";
    return {};
}

}  // namespace saccade::test
