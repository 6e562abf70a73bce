// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The host configuration's range check: defaults pass, each bad value names its key and range.
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "saccade/attention/host_config.hpp"
#include "saccade/error.hpp"

namespace saccade {
namespace {

// The message of the saccade::Error that validate() throws; a failure when it throws none.
std::string validation_error(const HostConfig& config) {
    try {
        validate(config, "host.yaml");
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no saccade::Error was thrown";
    return {};
}

TEST(HostConfig, DefaultsAreValidAndThePapersThreshold) {
    const HostConfig config;
    EXPECT_NO_THROW(validate(config));
    EXPECT_FLOAT_EQ(config.switching.uncertainty_threshold, 0.12f);
}

TEST(HostConfig, EachBadValueNamesItsKeyAndRange) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    struct Case {
        void (*spoil)(HostConfig&);
        std::string message;
    };
    const Case cases[] = {
        {[](HostConfig& c) { c.tracking.image.acceleration_sigma = -1; }, "tracking.image.acceleration_sigma = -1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.tracking.image.measurement_sigma = 0; }, "tracking.image.measurement_sigma = 0 is out of range: allowed > 0"},
        {[](HostConfig& c) { c.tracking.space.initial_velocity_sigma = 0; }, "tracking.space.initial_velocity_sigma = 0 is out of range: allowed > 0"},
        {[](HostConfig& c) { c.tracking.image.initial_position_sigma = 0; }, "tracking.image.initial_position_sigma = 0 is out of range: allowed > 0"},
        {[](HostConfig& c) { c.tracking.orientation_sigma = -1; }, "tracking.orientation_sigma = -1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.tracking.position_sigma = -1; }, "tracking.position_sigma = -1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.switching.L = -1; }, "switching.L = -1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.switching.uncertainty_threshold = 0; }, "switching.uncertainty_threshold = 0 is out of range: allowed > 0"},
        {[](HostConfig& c) { c.foa.fraction = 1.5f; }, "foa.fraction = 1.5 is out of range: allowed (0, 1]"},
        {[](HostConfig& c) { c.foa.surprise_floor = -1; }, "foa.surprise_floor = -1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.foa.margin = -0.1f; }, "foa.margin = -0.1 is out of range: allowed >= 0"},
        {[](HostConfig& c) { c.foa.min_side = 0; }, "foa.min_side = 0 is out of range: allowed >= 1"},
        {[](HostConfig& c) { c.foa.max_side = 16; }, "foa.max_side = 16 is out of range: allowed >= foa.min_side (32)"},
        {[](HostConfig& c) { c.foa.ior_decay = 1.1f; }, "foa.ior_decay = 1.1 is out of range: allowed [0, 1]"},
    };
    for (const Case& c : cases) {
        HostConfig config;
        c.spoil(config);
        EXPECT_EQ(validation_error(config), "host.yaml: " + c.message);
    }
    HostConfig not_a_number;
    not_a_number.tracking.space.measurement_sigma = nan;
    EXPECT_EQ(validation_error(not_a_number), "host.yaml: tracking.space.measurement_sigma = nan is out of range: allowed > 0");
    HostConfig infinite;
    infinite.switching.uncertainty_threshold = inf;
    EXPECT_EQ(validation_error(infinite), "host.yaml: switching.uncertainty_threshold = inf is out of range: allowed > 0");
}

}  // namespace
}  // namespace saccade
