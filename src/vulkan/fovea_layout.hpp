// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
// The goncalves model's planes in its Vulkan arena (src/vulkan/fovea_engine.cpp).
#include <cstdint>

#include <opencv2/core.hpp>

#include "saccade/config.hpp"

namespace saccade::vulkan {

// Where the planes live in the arena, in words. First what is uploaded every frame (the primed
// flag, the windows, the kernel taps, the weights, E, P, T, H, W, the BGR8 frame and the right
// one), then what stays on the device, last what is downloaded.
// Numbers the shaders read are floats, read through ld().
struct FoveaLayout {
    FoveaLayout(const GoncalvesConfig& config, cv::Size input) {
        cells = static_cast<uint32_t>(config.levels * config.size * config.size);
        uint32_t next = 0;
        const auto take = [&next](uint32_t words) {
            const uint32_t at = next;
            next += words;
            return at;
        };
        primed = take(1);
        unprimed = take(1);  // 0.0: the right image's fovea has no frame difference
        windows = take(4 * config.levels);
        taps = take(3 * (2 * config.radius() + 1));
        weights = take(9);
        maps = take(5 * cells);  // E, P, T, H, W
        const auto frame_words = static_cast<uint32_t>(input.area());  // a word per pixel (shaders/frame.glsl)
        frame = take(frame_words);
        right = take(frame_words);
        upload_end = next;
        previous = take(cells);
        F_right = take(cells);
        difference_right = take(cells);  // 0
        previous_right = take(cells);
        shift = take(cells);
        download_begin = next;
        F = take(cells);
        difference = take(cells);
        features = take(4 * cells);  // I0, I1, I2, M
        features_right = take(4 * cells);  // of them only I2 is used
        D = take(cells);
        S = take(cells);
        total = next;
    }
    uint32_t I2(uint32_t stack) const { return stack + 2 * cells; }
    uint32_t cells, primed, unprimed, windows, taps, weights, maps, frame, right, upload_end, previous, F_right, difference_right,
        previous_right, shift, download_begin, F, difference, features, features_right, D, S, total;
};

}  // namespace saccade::vulkan
