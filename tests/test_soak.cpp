// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The short soak: a few hundred frames through the controller on each backend, frame sizes
// changing midway, with bounded memory growth; and reallocation on a size change that gives back
// exactly what the old size held.
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "saccade/devices.hpp"
#include "vulkan/memory_in_use.hpp"
#include "soak/soak.hpp"
#include "test_data.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

class Soak : public test::VulkanTest, public ::testing::WithParamInterface<Backend> {};

// 200 frames of vtest.avi, alternating 768×576 and 640×480 every 20 frames: the start sample
// after 80 frames has seen both sizes twice, and both samples are at 640×480.
TEST_P(Soak, AFewHundredFramesWithSizeChangesKeepMemoryWithinTwoPercent) {
    const soak::SoakOptions options{.source = soak::Source::video, .backend = GetParam(), .frames = 200, .warmup = 80,
                                    .video = test::data_file("vtest.avi"), .resize_every = 20};
    const soak::SoakResult result = soak::run(options);
    SCOPED_TRACE(soak::describe(options, result));
    EXPECT_GT(result.start.resident_bytes, 10u << 20) << "the figure is real: a process with OpenCV holds more";
    EXPECT_LT(result.resident_growth(), 0.02);
    if (GetParam() == Backend::vulkan) {
        EXPECT_GT(result.start.device_bytes, 0u);
        EXPECT_EQ(result.end.device_bytes, result.start.device_bytes) << "both samples are at 640×480";
    } else {
        EXPECT_EQ(result.end.device_bytes, 0u);
    }
}

INSTANTIATE_TEST_SUITE_P(Backends, Soak, ::testing::Values(Backend::cpu, Backend::vulkan),
                         [](const auto& info) { return to_string(info.param); });

class SizeChanges : public test::VulkanTest {};

TEST_F(SizeChanges, GiveBackTheDeviceMemoryOfTheOldSize) {
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    cv::Mat large, small;
    video.read(large);
    cv::resize(large, small, {320, 256});
    Pipeline pipeline(Config{}, Backend::vulkan);
    const std::uint64_t none = vulkan::memory_in_use();
    pipeline.process(large);
    const std::uint64_t large_bytes = vulkan::memory_in_use() - none;
    pipeline.process(small);
    const std::uint64_t small_bytes = vulkan::memory_in_use() - none;
    EXPECT_GT(large_bytes, 4 * small_bytes) << "768×576 has 5.4 times the pixels of 320×256";
    for (int i = 0; i < 10; ++i) {
        pipeline.process(large);
        EXPECT_EQ(vulkan::memory_in_use() - none, large_bytes);
        pipeline.process(small);
        EXPECT_EQ(vulkan::memory_in_use() - none, small_bytes);
    }
}

}  // namespace
}  // namespace saccade
