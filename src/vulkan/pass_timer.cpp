// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/pass_timer.hpp"

#include <cstdint>

namespace saccade::vulkan {

PassTimer::PassTimer(const Context& context) : device_(context.device()), period_ns_(context.timestamp_period_ns()) {
    if (period_ns_ <= 0) return;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = static_cast<uint32_t>(max_model_passes) + 1;
    check(vk.vkCreateQueryPool(device_, &info, nullptr, &pool_), "creating a timestamp query pool");
}

PassTimer::~PassTimer() {
    if (pool_) vk.vkDestroyQueryPool(device_, pool_, nullptr);
}

void PassTimer::record_start(VkCommandBuffer commands) {
    passes_.clear();
    if (!pool_) return;
    vk.vkCmdResetQueryPool(commands, pool_, 0, static_cast<uint32_t>(max_model_passes) + 1);
    vk.vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, 0);
}

void PassTimer::record_end_of(VkCommandBuffer commands, Pass pass) {
    if (!pool_) return;
    passes_.push_back(pass);
    vk.vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, pool_, static_cast<uint32_t>(passes_.size()));
}

void PassTimer::read(std::vector<PassTime>& times) const {
    times.clear();
    if (!pool_ || passes_.empty()) return;
    std::vector<uint64_t> ticks(passes_.size() + 1);
    check(vk.vkGetQueryPoolResults(device_, pool_, 0, static_cast<uint32_t>(ticks.size()), ticks.size() * sizeof(uint64_t),
                                   ticks.data(), sizeof(uint64_t), VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "reading the timestamps");
    for (std::size_t i = 0; i < passes_.size(); ++i)
        times.push_back({std::string(pass_name(passes_[i])), static_cast<double>(ticks[i + 1] - ticks[i]) * period_ns_ * 1e-6});
}

}  // namespace saccade::vulkan
