// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Vulkan loader, opened at run time (dlopen), so that a machine without libvulkan still runs
// the CPU backend and `vulkan` can say what is missing instead of the program failing to start.
// Only the functions listed here are used; every one is fetched through vkGetInstanceProcAddr.
#define VK_NO_PROTOTYPES
#include <vulkan/vulkan.h>

#include <string>

namespace saccade::vulkan {

#define SACCADE_VK_GLOBAL_FUNCTIONS(X) \
    X(vkCreateInstance)                \
    X(vkEnumerateInstanceLayerProperties)

#define SACCADE_VK_INSTANCE_FUNCTIONS(X)        \
    X(vkDestroyInstance)                        \
    X(vkEnumeratePhysicalDevices)               \
    X(vkGetPhysicalDeviceProperties)            \
    X(vkGetPhysicalDeviceProperties2)           \
    X(vkGetPhysicalDeviceQueueFamilyProperties) \
    X(vkGetPhysicalDeviceMemoryProperties)      \
    X(vkCreateDevice)                           \
    X(vkCreateDebugUtilsMessengerEXT)           \
    X(vkDestroyDebugUtilsMessengerEXT)

#define SACCADE_VK_DEVICE_FUNCTIONS(X) \
    X(vkDestroyDevice)                 \
    X(vkGetDeviceQueue)                \
    X(vkCreateBuffer)                  \
    X(vkDestroyBuffer)                 \
    X(vkCreateBufferView)              \
    X(vkDestroyBufferView)             \
    X(vkGetBufferMemoryRequirements)   \
    X(vkAllocateMemory)                \
    X(vkFreeMemory)                    \
    X(vkBindBufferMemory)              \
    X(vkMapMemory)                     \
    X(vkCreateShaderModule)            \
    X(vkDestroyShaderModule)           \
    X(vkCreateDescriptorSetLayout)     \
    X(vkDestroyDescriptorSetLayout)    \
    X(vkCreatePipelineLayout)          \
    X(vkDestroyPipelineLayout)         \
    X(vkCreateComputePipelines)        \
    X(vkDestroyPipeline)               \
    X(vkCreateDescriptorPool)          \
    X(vkDestroyDescriptorPool)         \
    X(vkAllocateDescriptorSets)        \
    X(vkUpdateDescriptorSets)          \
    X(vkCreateCommandPool)             \
    X(vkDestroyCommandPool)            \
    X(vkAllocateCommandBuffers)        \
    X(vkFreeCommandBuffers)            \
    X(vkBeginCommandBuffer)            \
    X(vkEndCommandBuffer)              \
    X(vkCmdBindPipeline)               \
    X(vkCmdBindDescriptorSets)         \
    X(vkCmdPushConstants)              \
    X(vkCmdDispatch)                   \
    X(vkCmdPipelineBarrier)            \
    X(vkCmdCopyBuffer)                 \
    X(vkCreateFence)                   \
    X(vkDestroyFence)                  \
    X(vkResetFences)                   \
    X(vkWaitForFences)                 \
    X(vkQueueSubmit)                   \
    X(vkCreateQueryPool)               \
    X(vkDestroyQueryPool)              \
    X(vkCmdResetQueryPool)             \
    X(vkCmdWriteTimestamp)             \
    X(vkGetQueryPoolResults)

struct Functions {
#define SACCADE_VK_DECLARE(name) PFN_##name name = nullptr;
    SACCADE_VK_GLOBAL_FUNCTIONS(SACCADE_VK_DECLARE)
    SACCADE_VK_INSTANCE_FUNCTIONS(SACCADE_VK_DECLARE)
    SACCADE_VK_DEVICE_FUNCTIONS(SACCADE_VK_DECLARE)
#undef SACCADE_VK_DECLARE
};

// The process-wide table. The instance and device functions are the loader's trampolines, valid
// for every instance and device once fetched through any instance.
extern Functions vk;

// Opens libvulkan.so.1 and fetches the global functions; throws saccade::Error without a loader.
void load_global_functions();
void load_instance_functions(VkInstance instance);

// Throws saccade::Error "<what>: VK_ERROR_…" unless result is VK_SUCCESS.
void check(VkResult result, const std::string& what);
std::string to_string(VkResult result);

}  // namespace saccade::vulkan
