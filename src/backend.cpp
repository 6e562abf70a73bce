// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "saccade/backend.hpp"

#include "saccade/error.hpp"

namespace saccade {

std::string to_string(Backend backend) {
    switch (backend) {
        case Backend::cpu: return "cpu";
        case Backend::vulkan: return "vulkan";
        case Backend::automatic: return "auto";
    }
    return "unknown";
}

Backend parse_backend(const std::string& name) {
    if (name == "cpu") return Backend::cpu;
    if (name == "vulkan") return Backend::vulkan;
    if (name == "auto") return Backend::automatic;
    throw Error("unknown backend '" + name + "': cpu, vulkan or auto expected");
}

}  // namespace saccade
