// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Device faults on demand, for the tests of what happens after them: a lost device at a submit,
// device memory running out at an allocation. Set in the process by inject_fault(), or for the
// program by the environment: SACCADE_VK_FAULT=submit:N (the N-th submit, counting from 1,
// fails with VK_ERROR_DEVICE_LOST) or allocate:N (the N-th device allocation fails with
// VK_ERROR_OUT_OF_DEVICE_MEMORY). Without either, each site costs one atomic load.
#include "vulkan/loader.hpp"

namespace saccade::vulkan {

enum class FaultSite { submit, allocate };

// The nth call at `site` from now (1: the next one) fails; 0 clears the fault.
void inject_fault(FaultSite site, long nth);
// Called at each site before the real call: the injected failure, else VK_SUCCESS.
VkResult injected_fault(FaultSite site);

}  // namespace saccade::vulkan
