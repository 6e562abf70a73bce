// The range check of the host configuration, with the message shape of the library's
// configuration: `where: key = value is out of range: allowed …`.
#include "host_config.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <type_traits>
#include <utility>

#include "saccade/error.hpp"

namespace saccade {
namespace {

// Shortest text that reads back as the same float: 0.1f prints as 0.1.
std::string format(float value) {
    std::array<char, 32> text{};
    const auto end = std::to_chars(text.data(), text.data() + text.size(), value).ptr;
    return std::string(text.data(), end);
}

std::string format(int value) { return std::to_string(value); }

struct Checker {
    const std::string& where;

    template <class T>
    void operator()(std::string_view key, T value, bool ok, std::string_view allowed) const {
        // NaN fails every comparison but inf passes one-sided bounds: test finiteness too.
        if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(value);
        if (!ok)
            throw Error(where + ": " + std::string(key) + " = " + format(value) +
                        " is out of range: allowed " + std::string(allowed));
    }
};

}  // namespace

void validate(const HostConfig& config, const std::string& where) {
    const Checker check{where};
    for (const auto& [prefix, k] : {std::pair{"tracking.image.", config.tracking.image}, {"tracking.space.", config.tracking.space}}) {
        const std::string key(prefix);
        check(key + "acceleration_sigma", k.acceleration_sigma, k.acceleration_sigma >= 0, ">= 0");
        check(key + "measurement_sigma", k.measurement_sigma, k.measurement_sigma > 0, "> 0");
        check(key + "initial_velocity_sigma", k.initial_velocity_sigma, k.initial_velocity_sigma > 0, "> 0");
    }

    const SwitchingConfig& s = config.switching;
    check("switching.L", s.L, s.L >= 0, ">= 0");
    check("switching.uncertainty_threshold", s.uncertainty_threshold, s.uncertainty_threshold > 0, "> 0");

    const FoaConfig& f = config.foa;
    check("foa.fraction", f.fraction, f.fraction > 0 && f.fraction <= 1, "(0, 1]");
    check("foa.margin", f.margin, f.margin >= 0, ">= 0");
    check("foa.min_side", f.min_side, f.min_side >= 1, ">= 1");
    check("foa.max_side", f.max_side, f.max_side >= f.min_side, ">= foa.min_side (" + format(f.min_side) + ")");
    check("foa.ior_decay", f.ior_decay, f.ior_decay >= 0 && f.ior_decay <= 1, "[0, 1]");
}

}  // namespace saccade
