// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The Gaussian-derivative taps of the Gonçalves model's features, made once per configuration:
// the CPU reference filters with them and the Vulkan backend uploads them.
#include <array>
#include <vector>

#include "saccade/config.hpp"

namespace saccade::model {

// Correlation taps, offsets −radius … radius, of the sampled Gaussian g (order 0) and its first
// and second derivatives, scaled so that they are exact on polynomials: Σ k0 = 1; Σ k1 = 0 and
// Σ t·k1(t) = 1; Σ k2 = 0, Σ t·k2 = 0 and Σ t²·k2(t) = 2. So order 1 of the ramp x gives 1 and
// order 2 of x²/2 gives 1.
struct DerivativeKernels {
    int radius = 0;
    std::array<std::vector<float>, 3> taps;
};
DerivativeKernels make_derivative_kernels(const GoncalvesConfig& config);

}  // namespace saccade::model
