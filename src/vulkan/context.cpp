// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/context.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "saccade/error.hpp"
#include "vulkan/fault_injection.hpp"

namespace saccade::vulkan {

namespace {

std::atomic<long> validation_messages{0};

constexpr const char* validation_layer = "VK_LAYER_KHRONOS_validation";

bool validation_requested() {
    const char* value = std::getenv("SACCADE_VK_VALIDATION");
    return value && std::strcmp(value, "1") == 0;
}

VKAPI_ATTR VkBool32 VKAPI_CALL on_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT, const VkDebugUtilsMessengerCallbackDataEXT* data,
                                          void*) {
    if (severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) {
        ++validation_messages;
        std::fprintf(stderr, "saccade: Vulkan validation: %s\n", data->pMessage);
    }
    return VK_FALSE;
}

bool has_layer(const char* name) {
    uint32_t count = 0;
    vk.vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vk.vkEnumerateInstanceLayerProperties(&count, layers.data());
    for (const auto& layer : layers)
        if (std::strcmp(layer.layerName, name) == 0) return true;
    return false;
}

int type_rank(VkPhysicalDeviceType type) {
    switch (type) {
        case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 4;
        case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 3;
        case VK_PHYSICAL_DEVICE_TYPE_CPU: return 1;
        default: return 2;
    }
}

}  // namespace

long validation_message_count() { return validation_messages.load(); }

Instance::Instance() {
    load_global_functions();
    const bool validate = validation_requested();
    if (validate && !has_layer(validation_layer))
        throw Error("SACCADE_VK_VALIDATION=1 but the layer VK_LAYER_KHRONOS_validation is not installed "
                    "(vulkan-validationlayers)");
    VkApplicationInfo application{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    application.pApplicationName = "saccade";
    application.apiVersion = VK_API_VERSION_1_2;
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &application;
    if (validate) {
        info.enabledLayerCount = 1;
        info.ppEnabledLayerNames = &validation_layer;
        info.enabledExtensionCount = 1;
        info.ppEnabledExtensionNames = &extension;
    }
    check(vk.vkCreateInstance(&info, nullptr, &instance_), "creating the instance");
    load_instance_functions(instance_);
    if (validate) {
        VkDebugUtilsMessengerCreateInfoEXT messenger{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
        messenger.messageSeverity =
            VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
        messenger.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
        messenger.pfnUserCallback = on_message;
        const VkResult result = vk.vkCreateDebugUtilsMessengerEXT(instance_, &messenger, nullptr, &messenger_);
        if (result != VK_SUCCESS) {
            vk.vkDestroyInstance(instance_, nullptr);
            check(result, "creating the validation messenger");
        }
    }
}

Instance::~Instance() {
    if (messenger_) vk.vkDestroyDebugUtilsMessengerEXT(instance_, messenger_, nullptr);
    vk.vkDestroyInstance(instance_, nullptr);
}

std::vector<VkPhysicalDevice> Instance::physical_devices() const {
    uint32_t count = 0;
    check(vk.vkEnumeratePhysicalDevices(instance_, &count, nullptr), "enumerating the devices");
    std::vector<VkPhysicalDevice> devices(count);
    check(vk.vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "enumerating the devices");
    devices.resize(count);
    return devices;
}

namespace {
std::vector<VkQueueFamilyProperties> queue_families(VkPhysicalDevice device) {
    uint32_t count = 0;
    vk.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vk.vkGetPhysicalDeviceQueueFamilyProperties(device, &count, families.data());
    return families;
}
}  // namespace

int compute_queue_family(VkPhysicalDevice device) {
    const auto families = queue_families(device);
    for (std::size_t i = 0; i < families.size(); ++i)
        if (families[i].queueFlags & VK_QUEUE_COMPUTE_BIT) return static_cast<int>(i);
    return -1;
}

int default_device(const std::vector<VkPhysicalDevice>& devices) {
    int best = -1, best_rank = 0;
    for (std::size_t i = 0; i < devices.size(); ++i) {
        if (compute_queue_family(devices[i]) < 0) continue;
        VkPhysicalDeviceProperties properties;
        vk.vkGetPhysicalDeviceProperties(devices[i], &properties);
        if (type_rank(properties.deviceType) > best_rank) {
            best = static_cast<int>(i);
            best_rank = type_rank(properties.deviceType);
        }
    }
    return best;
}

int resolve_device(const std::vector<VkPhysicalDevice>& devices, int requested) {
    if (devices.empty()) throw Error("no Vulkan device: the loader found no driver (ICD); install mesa-vulkan-drivers");
    std::string origin = "--device";
    if (requested < 0) {
        if (const char* env = std::getenv("SACCADE_VK_DEVICE"); env && *env) {
            char* end = nullptr;
            const long value = std::strtol(env, &end, 10);
            if (*end != '\0' || value < 0) throw Error(std::string("SACCADE_VK_DEVICE='") + env + "': a device index expected");
            requested = static_cast<int>(value);
            origin = "SACCADE_VK_DEVICE";
        }
    }
    if (requested < 0) {
        const int chosen = default_device(devices);
        if (chosen < 0) throw Error("no Vulkan device with a compute queue");
        return chosen;
    }
    if (requested >= static_cast<int>(devices.size()))
        throw Error(origin + " " + std::to_string(requested) + ": there are " + std::to_string(devices.size()) +
                    " Vulkan devices (0 … " + std::to_string(devices.size() - 1) + "; see `saccade devices`)");
    if (compute_queue_family(devices[requested]) < 0)
        throw Error(origin + " " + std::to_string(requested) + ": the device has no compute queue");
    return requested;
}

Context::Context(int requested_device) {
    const auto devices = instance_.physical_devices();
    index_ = resolve_device(devices, requested_device);
    physical_ = devices[index_];
    vk.vkGetPhysicalDeviceProperties(physical_, &properties_);
    if (properties_.apiVersion < VK_API_VERSION_1_1)
        throw Error(std::string("Vulkan device ") + properties_.deviceName + " supports only Vulkan 1.0; 1.1 is needed");
    vk.vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    queue_family_ = static_cast<uint32_t>(compute_queue_family(physical_));
    if (queue_families(physical_)[queue_family_].timestampValidBits > 0)
        timestamp_period_ns_ = properties_.limits.timestampPeriod;
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queue.queueFamilyIndex = queue_family_;
    queue.queueCount = 1;
    queue.pQueuePriorities = &priority;
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queue;
    check(vk.vkCreateDevice(physical_, &info, nullptr, &device_), std::string("creating the device ") + properties_.deviceName);
    vk.vkGetDeviceQueue(device_, queue_family_, 0, &queue_);
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    const VkResult result = vk.vkCreateFence(device_, &fence, nullptr, &fence_);
    if (result != VK_SUCCESS) {
        vk.vkDestroyDevice(device_, nullptr);
        check(result, "creating a fence");
    }
}

Context::~Context() {
    vk.vkDestroyFence(device_, fence_, nullptr);
    vk.vkDestroyDevice(device_, nullptr);
}

void Context::submit_and_wait(const std::vector<VkCommandBuffer>& commands) const {
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = static_cast<uint32_t>(commands.size());
    submit.pCommandBuffers = commands.data();
    const std::lock_guard lock(queue_mutex_);
    // Made only to throw: the per-frame path allocates nothing.
    const auto lost = [this](const char* when) {
        return DeviceLost(std::string("the Vulkan device ") + properties_.deviceName + " was lost " + when);
    };
    if (lost_) throw lost("at an earlier frame");
    check(vk.vkResetFences(device_, 1, &fence_), "resetting a fence");
    VkResult result = injected_fault(FaultSite::submit);
    if (result == VK_SUCCESS) result = vk.vkQueueSubmit(queue_, 1, &submit, fence_);
    if (result == VK_SUCCESS) result = vk.vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX);
    if (result == VK_ERROR_DEVICE_LOST) {
        lost_ = true;
        throw lost("while running a frame (VK_ERROR_DEVICE_LOST)");
    }
    check(result, "running a frame");
}

}  // namespace saccade::vulkan
