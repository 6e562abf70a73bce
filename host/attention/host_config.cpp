// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The range check of the host configuration, with the message shape of the library's
// configuration: `where: key = value is out of range: allowed …`.
#include "saccade/attention/host_config.hpp"

#include <utility>

#include "saccade/error.hpp"
#include "yaml_fields.hpp"

namespace saccade {

void validate(const HostConfig& config, const std::string& where) {
    const yaml::RangeCheck check{where};
    for (const auto& [prefix, k] : {std::pair{"tracking.image.", config.tracking.image}, {"tracking.space.", config.tracking.space}}) {
        const std::string key(prefix);
        check(key + "acceleration_sigma", k.acceleration_sigma, k.acceleration_sigma >= 0, ">= 0");
        check(key + "measurement_sigma", k.measurement_sigma, k.measurement_sigma > 0, "> 0");
        check(key + "initial_position_sigma", k.initial_position_sigma, k.initial_position_sigma > 0, "> 0");
        check(key + "initial_velocity_sigma", k.initial_velocity_sigma, k.initial_velocity_sigma > 0, "> 0");
    }
    check("tracking.orientation_sigma", config.tracking.orientation_sigma, config.tracking.orientation_sigma >= 0, ">= 0");
    check("tracking.position_sigma", config.tracking.position_sigma, config.tracking.position_sigma >= 0, ">= 0");

    const SwitchingConfig& s = config.switching;
    check("switching.L", s.L, s.L >= 0, ">= 0");
    check("switching.uncertainty_threshold", s.uncertainty_threshold, s.uncertainty_threshold > 0, "> 0");

    const FoaConfig& f = config.foa;
    check("foa.surprise_floor", f.surprise_floor, f.surprise_floor >= 0, ">= 0");
    check("foa.fraction", f.fraction, f.fraction > 0 && f.fraction <= 1, "(0, 1]");
    check("foa.margin", f.margin, f.margin >= 0, ">= 0");
    check("foa.min_side", f.min_side, f.min_side >= 1, ">= 1");
    check("foa.max_side", f.max_side, f.max_side >= f.min_side, ">= foa.min_side (" + yaml::format(f.min_side) + ")");
    check("foa.ior_decay", f.ior_decay, f.ior_decay >= 0 && f.ior_decay <= 1, "[0, 1]");
}

}  // namespace saccade
