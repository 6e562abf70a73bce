// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/loader.hpp"

#include <dlfcn.h>

#include <mutex>

#include "saccade/error.hpp"

namespace saccade::vulkan {

Functions vk;

namespace {
PFN_vkGetInstanceProcAddr get_instance_proc_addr = nullptr;
std::mutex load_mutex;
}  // namespace

void load_global_functions() {
    const std::lock_guard lock(load_mutex);
    if (get_instance_proc_addr) return;
    void* library = dlopen("libvulkan.so.1", RTLD_NOW | RTLD_LOCAL);  // kept open for the process
    if (!library) throw Error("no Vulkan loader: libvulkan.so.1 cannot be opened (install libvulkan1)");
    get_instance_proc_addr = reinterpret_cast<PFN_vkGetInstanceProcAddr>(dlsym(library, "vkGetInstanceProcAddr"));
    if (!get_instance_proc_addr) throw Error("the Vulkan loader libvulkan.so.1 has no vkGetInstanceProcAddr");
#define SACCADE_VK_LOAD(name) vk.name = reinterpret_cast<PFN_##name>(get_instance_proc_addr(nullptr, #name));
    SACCADE_VK_GLOBAL_FUNCTIONS(SACCADE_VK_LOAD)
#undef SACCADE_VK_LOAD
}

void load_instance_functions(VkInstance instance) {
    const std::lock_guard lock(load_mutex);
#define SACCADE_VK_LOAD(name) vk.name = reinterpret_cast<PFN_##name>(get_instance_proc_addr(instance, #name));
    // The debug-utils functions exist only for an instance with the validation layer's extension:
    // where the process's first instance had none, a later one with it loads them.
    if (!vk.vkCreateDebugUtilsMessengerEXT) {
        SACCADE_VK_LOAD(vkCreateDebugUtilsMessengerEXT)
        SACCADE_VK_LOAD(vkDestroyDebugUtilsMessengerEXT)
    }
    if (vk.vkCreateDevice) return;
    SACCADE_VK_INSTANCE_FUNCTIONS(SACCADE_VK_LOAD)
    SACCADE_VK_DEVICE_FUNCTIONS(SACCADE_VK_LOAD)
#undef SACCADE_VK_LOAD
}

std::string to_string(VkResult result) {
    switch (result) {
        case VK_SUCCESS: return "VK_SUCCESS";
        case VK_ERROR_OUT_OF_HOST_MEMORY: return "VK_ERROR_OUT_OF_HOST_MEMORY";
        case VK_ERROR_OUT_OF_DEVICE_MEMORY: return "VK_ERROR_OUT_OF_DEVICE_MEMORY";
        case VK_ERROR_INITIALIZATION_FAILED: return "VK_ERROR_INITIALIZATION_FAILED";
        case VK_ERROR_DEVICE_LOST: return "VK_ERROR_DEVICE_LOST";
        case VK_ERROR_LAYER_NOT_PRESENT: return "VK_ERROR_LAYER_NOT_PRESENT";
        case VK_ERROR_EXTENSION_NOT_PRESENT: return "VK_ERROR_EXTENSION_NOT_PRESENT";
        case VK_ERROR_INCOMPATIBLE_DRIVER: return "VK_ERROR_INCOMPATIBLE_DRIVER (no Vulkan driver, ICD, found)";
        case VK_TIMEOUT: return "VK_TIMEOUT";
        default: return "VkResult " + std::to_string(static_cast<int>(result));
    }
}

void check(VkResult result, const std::string& what) {
    if (result != VK_SUCCESS) throw Error("Vulkan: " + what + " failed: " + to_string(result));
}

}  // namespace saccade::vulkan
