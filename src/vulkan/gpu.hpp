// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// A Vulkan device ready for the passes: its context and its warmed pipelines, shared by every
// engine in the process that asks for the same device (creating them costs 0.1–1 s on lavapipe).
#include <memory>
#include <mutex>
#include <span>

#include "vulkan/context.hpp"
#include "vulkan/kernels.hpp"

namespace saccade::vulkan {

struct Gpu {
    explicit Gpu(int requested_device);
    // The pipelines of `kernels` that the device has not made yet, made and warmed up: each
    // engine prepares the kernels its model dispatches, once per device. Thread-safe.
    void prepare(std::span<const Kernel> kernels);

    Context context;
    Kernels kernels;

private:
    std::mutex preparing_;
};

// requested_device < 0: SACCADE_VK_DEVICE or the default choice. Throws saccade::Error when no
// device is usable. The device stays for the process; once it is lost, the next call creates a
// new one.
std::shared_ptr<Gpu> shared_gpu(int requested_device);

}  // namespace saccade::vulkan
