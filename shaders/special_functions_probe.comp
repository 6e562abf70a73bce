// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#version 450
// Not a pass: evaluates the GLSL lnΓ and ψ of the surprise pass at given points, for the test
// that checks them against std::lgamma and a double digamma.
#extension GL_GOOGLE_include_directive : require
#include "common.glsl"
#include "special_functions.glsl"

layout(local_size_x = 64) in;
layout(push_constant) uniform Params {
    uint points, results;  // results: lnΓ(x), ψ(x) per point
    uint count;
} pc;

void main() {
    const uint i = gl_GlobalInvocationID.x;
    if (i >= pc.count) return;
    const float x = ld(pc.points + i);
    st(pc.results + 2u * i, ln_gamma(x));
    st(pc.results + 2u * i + 1u, digamma(x));
}
