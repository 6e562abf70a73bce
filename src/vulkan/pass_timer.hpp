// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// Per-pass device times from timestamp queries: one timestamp where the frame's passes start and
// one after each pass, in a query pool that the recorded command buffer resets every frame.
// Does nothing on a device whose compute queue has no timestamps.
#include <vector>

#include "pass_table.hpp"
#include "saccade/maps.hpp"
#include "vulkan/context.hpp"

namespace saccade::vulkan {

class PassTimer {
public:
    explicit PassTimer(const Context& context);
    ~PassTimer();
    PassTimer(const PassTimer&) = delete;
    PassTimer& operator=(const PassTimer&) = delete;

    void record_start(VkCommandBuffer commands);
    void record_end_of(VkCommandBuffer commands, Pass pass);
    // After the submission has completed.
    void read(std::vector<PassTime>& times) const;

private:
    VkDevice device_;
    double period_ns_;
    VkQueryPool pool_ = VK_NULL_HANDLE;
    std::vector<Pass> passes_;  // as recorded
};

}  // namespace saccade::vulkan
