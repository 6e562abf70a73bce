// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Vulkan instance and one logical device with its compute queue. With SACCADE_VK_VALIDATION=1
// in the environment the instance enables VK_LAYER_KHRONOS_validation and counts every warning
// and error it reports (validation_message_count), so that tests can require none.
#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include "vulkan/loader.hpp"

namespace saccade::vulkan {

long validation_message_count();

class Instance {
public:
    Instance();
    ~Instance();
    Instance(const Instance&) = delete;
    Instance& operator=(const Instance&) = delete;

    VkInstance handle() const { return instance_; }
    std::vector<VkPhysicalDevice> physical_devices() const;

private:
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
};

// The queue family with compute, or −1.
int compute_queue_family(VkPhysicalDevice device);
// The default choice: a discrete GPU, then an integrated one, then any other, then a CPU
// device; only devices with a compute queue. −1 when there is none.
int default_device(const std::vector<VkPhysicalDevice>& devices);
// `requested` ≥ 0 wins, then SACCADE_VK_DEVICE, then default_device. Throws saccade::Error when
// the index is out of range, the device has no compute queue or there is no device at all.
int resolve_device(const std::vector<VkPhysicalDevice>& devices, int requested);

class Context {
public:
    explicit Context(int requested_device);
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkDevice device() const { return device_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    const VkPhysicalDeviceMemoryProperties& memory() const { return memory_; }
    int index() const { return index_; }
    uint32_t queue_family() const { return queue_family_; }
    // Nanoseconds per timestamp tick; 0 where the compute queue has no timestamps.
    double timestamp_period_ns() const { return timestamp_period_ns_; }
    // Submits command buffers in one submission and waits for them; serialised, since engines
    // share the queue. Throws saccade::DeviceLost when the device is lost, then and ever after.
    void submit_and_wait(const std::vector<VkCommandBuffer>& commands) const;
    // The device was lost: nothing more runs on it; shared_gpu() makes a new one.
    bool lost() const { return lost_.load(); }

private:
    Instance instance_;
    int index_ = -1;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    uint32_t queue_family_ = 0;
    double timestamp_period_ns_ = 0;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    mutable std::mutex queue_mutex_;
    mutable std::atomic<bool> lost_{false};
};

}  // namespace saccade::vulkan
