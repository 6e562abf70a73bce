// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// list_vulkan_devices (include/saccade/devices.hpp): what `saccade devices` prints.
#include "saccade/devices.hpp"

#include <cstring>

#include "vulkan/context.hpp"

namespace saccade {

namespace {

std::string type_name(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete";
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated";
        case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual";
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return "cpu";
        default: return "other";
    }
}

std::string version_string(uint32_t version) {
    return std::to_string(VK_API_VERSION_MAJOR(version)) + "." + std::to_string(VK_API_VERSION_MINOR(version)) + "." +
           std::to_string(VK_API_VERSION_PATCH(version));
}

// The driver's name and version text (VkPhysicalDeviceDriverProperties, core in Vulkan 1.2).
std::string driver_text(VkPhysicalDevice device, const VkPhysicalDeviceProperties& properties) {
    if (properties.apiVersion < VK_API_VERSION_1_2) return "driver version " + std::to_string(properties.driverVersion);
    VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
    VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties2.pNext = &driver;
    vulkan::vk.vkGetPhysicalDeviceProperties2(device, &properties2);
    return std::string(driver.driverName) + " (" + driver.driverInfo + ")";
}

DeviceInfo describe(VkPhysicalDevice device, int index, int chosen) {
    VkPhysicalDeviceProperties properties;
    vulkan::vk.vkGetPhysicalDeviceProperties(device, &properties);
    DeviceInfo info;
    info.index = index;
    info.name = properties.deviceName;
    info.type = type_name(properties.deviceType);
    info.driver = driver_text(device, properties);
    info.api_version = version_string(properties.apiVersion);
    info.has_compute_queue = vulkan::compute_queue_family(device) >= 0;
    info.max_workgroup_invocations = properties.limits.maxComputeWorkGroupInvocations;
    info.max_storage_buffer_range = properties.limits.maxStorageBufferRange;
    info.max_push_constants_size = properties.limits.maxPushConstantsSize;
    info.timestamp_period_ns = properties.limits.timestampComputeAndGraphics ? properties.limits.timestampPeriod : 0;
    info.chosen_by_default = index == chosen;
    return info;
}

}  // namespace

std::vector<DeviceInfo> list_vulkan_devices() {
    const vulkan::Instance instance;
    const auto devices = instance.physical_devices();
    const int chosen = vulkan::default_device(devices);
    std::vector<DeviceInfo> list;
    for (std::size_t i = 0; i < devices.size(); ++i) list.push_back(describe(devices[i], static_cast<int>(i), chosen));
    return list;
}

DeviceInfo vulkan_device(int requested) {
    const vulkan::Instance instance;
    const auto devices = instance.physical_devices();
    const int index = vulkan::resolve_device(devices, requested);
    return describe(devices[index], index, vulkan::default_device(devices));
}

}  // namespace saccade
