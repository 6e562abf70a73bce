// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "vulkan/gpu.hpp"

#include <cstdlib>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "vulkan/arena.hpp"
#include "vulkan/recorder.hpp"

namespace saccade::vulkan {

namespace {

// Drivers like lavapipe compile a pipeline at its first dispatch (30–100 ms each): one dispatch
// of each new kernel on a small zeroed arena, with all sizes 0 so that none does any work, moves
// that to the engine's construction.
void warm_up(const Gpu& gpu, std::span<const Kernel> kernels) {
    const Arena arena(gpu.context, 256);
    std::fill_n(arena.host(), arena.words(), 0u);
    Recorder recorder(gpu, arena);
    recorder.begin();
    arena.record_upload(recorder.commands(), 0, arena.words());
    for (const Kernel kernel : kernels) recorder.dispatch_zeroed(kernel, 1);
    arena.record_download(recorder.commands(), 0, 0);
    recorder.end();
    recorder.submit_and_wait();
}

}  // namespace

Gpu::Gpu(int requested_device) : context(requested_device), kernels(context) {}

void Gpu::prepare(std::span<const Kernel> wanted) {
    const std::lock_guard lock(preparing_);
    const std::vector<Kernel> made = kernels.create(wanted);
    if (!made.empty()) warm_up(*this, made);
}

std::shared_ptr<Gpu> shared_gpu(int requested_device) {
    static std::mutex mutex;
    // A device, once made, stays for the process, also while no pipeline uses it: made anew for
    // each pipeline (the world soak makes one per experiment), lavapipe's threads left 3.3 MiB
    // resident in a new malloc arena each time, which malloc_trim does not give back, and the
    // 10,000-frame world soak grew by 7.1 %. Never destroyed (a leaked map): at exit, static
    // destruction would tear it down while the loader and the driver tear down themselves.
    static auto& gpus = *new std::map<std::string, std::shared_ptr<Gpu>>;
    const char* env = std::getenv("SACCADE_VK_DEVICE");
    const std::string key = requested_device >= 0 ? std::to_string(requested_device) : std::string("env:") + (env ? env : "");
    const std::lock_guard lock(mutex);
    // A lost device is not handed out again: its users fail, a new pipeline gets a new device.
    if (auto& gpu = gpus[key]; gpu && !gpu->context.lost()) return gpu;
    auto gpu = std::make_shared<Gpu>(requested_device);
    gpus[key] = gpu;
    return gpu;
}

}  // namespace saccade::vulkan
