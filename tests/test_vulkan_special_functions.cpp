// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The GLSL lnΓ and ψ of the surprise pass against std::lgamma and a double-precision digamma,
// over α from 1e-4 (accumulate mode forgets α towards 0 where n stays 0) to 200 (beyond the
// accumulate-mode fixed point n/(1 − ξ) for ξ up to 0.99), which covers paper mode's [A, A + 2].
// Error measure: |GLSL − reference| / max(1, |reference|): relative where |value| ≥ 1 and
// absolute below, since both functions have roots (lnΓ at 1 and 2, ψ at 1.4616) where no
// float evaluation has a small relative error.
#include <array>
#include <cmath>
#include <functional>

#include "saccade/error.hpp"
#include "special_functions.hpp"
#include "vulkan/arena.hpp"
#include "vulkan/gpu.hpp"
#include "vulkan/push_constants.hpp"
#include "vulkan/recorder.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

// The test-only kernel, which no engine prepares.
constexpr std::array probe{vulkan::Kernel::special_functions_probe};

class VulkanSpecialFunctions : public test::VulkanTest {};

TEST_F(VulkanSpecialFunctions, LnGammaAndDigammaAgreeWithDoublePrecision) {
    const auto gpu = vulkan::shared_gpu(-1);
    gpu->prepare(probe);
    std::vector<float> points;
    for (double x = 1e-4; x < 200; x *= 1.01) points.push_back(static_cast<float>(x));
    for (int i = 0; i <= 2000; ++i) points.push_back(1.0f + 2.0f * static_cast<float>(i) / 2000);  // paper mode, A = 1
    const auto count = static_cast<uint32_t>(points.size());
    const vulkan::Arena arena(gpu->context, 3 * count);
    std::copy(points.begin(), points.end(), arena.host_float(0));
    vulkan::Recorder recorder(*gpu, arena);
    recorder.begin();
    arena.record_upload(recorder.commands(), 0, count);
    recorder.dispatch(vulkan::Kernel::special_functions_probe, vulkan::SpecialFunctionsProbeParams{0, count, count},
                      vulkan::groups(count, recorder.local_size(vulkan::Kernel::special_functions_probe).x));
    arena.record_download(recorder.commands(), count, 3 * count);
    recorder.end();
    recorder.submit_and_wait();
    const float* results = arena.host_float(count);
    double worst_lgamma = 0, worst_digamma = 0;
    for (uint32_t i = 0; i < count; ++i) {
        const double x = points[i];
        const double lgamma = std::lgamma(x), psi = digamma(x);
        worst_lgamma = std::max(worst_lgamma, std::abs(results[2 * i] - lgamma) / std::max(1.0, std::abs(lgamma)));
        worst_digamma = std::max(worst_digamma, std::abs(results[2 * i + 1] - psi) / std::max(1.0, std::abs(psi)));
    }
    EXPECT_LE(worst_lgamma, 1e-5);
    EXPECT_LE(worst_digamma, 1e-5);
    RecordProperty("worst_lgamma", std::to_string(worst_lgamma));
    RecordProperty("worst_digamma", std::to_string(worst_digamma));
    std::printf("worst lgamma %.3g digamma %.3g\n", worst_lgamma, worst_digamma);
}

// A struct that does not match the shader's push-constant block (a member left out on one side)
// is refused when the dispatch is recorded, naming the kernel, before the device sees it.
TEST_F(VulkanSpecialFunctions, APushConstantStructThatDiffersFromTheShadersIsRefused) {
    const auto gpu = vulkan::shared_gpu(-1);
    gpu->prepare(probe);
    EXPECT_EQ(gpu->kernels.push_constant_bytes(vulkan::Kernel::special_functions_probe), sizeof(vulkan::SpecialFunctionsProbeParams));
    const vulkan::Arena arena(gpu->context, 64);
    vulkan::Recorder recorder(*gpu, arena);
    recorder.begin();
    struct Short {
        uint32_t points, results;
    };
    struct Long {
        uint32_t points, results, count, extra;
    };
    for (const auto& dispatch : std::vector<std::function<void()>>{
             [&] { recorder.dispatch(vulkan::Kernel::special_functions_probe, Short{0, 0}, 1); },
             [&] { recorder.dispatch(vulkan::Kernel::special_functions_probe, Long{0, 0, 0, 0}, 1); }}) {
        try {
            dispatch();
            ADD_FAILURE() << "a struct of another size was pushed";
        } catch (const Error& error) {
            EXPECT_NE(std::string(error.what()).find("push constants of special_functions_probe"), std::string::npos) << error.what();
        }
    }
    recorder.dispatch(vulkan::Kernel::special_functions_probe, vulkan::SpecialFunctionsProbeParams{0, 0, 0}, 1);  // the right one
    recorder.end();
}

}  // namespace
}  // namespace saccade
