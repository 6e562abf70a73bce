// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/fault_injection.hpp"

#include <array>
#include <atomic>
#include <charconv>
#include <cstdlib>
#include <mutex>
#include <string_view>

#include "saccade/error.hpp"

namespace saccade::vulkan {

namespace {

// Calls left before the failing one at each site; 0: no fault.
std::array<std::atomic<long>, 2> countdown{};

std::atomic<long>& counter(FaultSite site) { return countdown[static_cast<std::size_t>(site)]; }

void read_environment() {
    const char* value = std::getenv("SACCADE_VK_FAULT");
    if (!value || !*value) return;
    const std::string_view text(value);
    const auto colon = text.find(':');
    const std::string_view kind = text.substr(0, colon);
    long nth = 0;
    const char* digits = colon == std::string_view::npos ? text.end() : text.data() + colon + 1;
    const auto [end, error] = std::from_chars(digits, text.data() + text.size(), nth);
    if ((kind != "submit" && kind != "allocate") || error != std::errc() || end != text.data() + text.size() || nth < 1)
        throw Error(std::string("SACCADE_VK_FAULT='") + value + "': submit:N or allocate:N with N >= 1 expected");
    inject_fault(kind == "submit" ? FaultSite::submit : FaultSite::allocate, nth);
}

}  // namespace

void inject_fault(FaultSite site, long nth) { counter(site).store(nth); }

VkResult injected_fault(FaultSite site) {
    static std::once_flag environment_read;
    std::call_once(environment_read, read_environment);
    std::atomic<long>& left = counter(site);
    long now = left.load();
    while (now > 0 && !left.compare_exchange_weak(now, now - 1)) {
    }
    if (now != 1) return VK_SUCCESS;
    return site == FaultSite::submit ? VK_ERROR_DEVICE_LOST : VK_ERROR_OUT_OF_DEVICE_MEMORY;
}

}  // namespace saccade::vulkan
