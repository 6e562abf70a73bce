// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Faults: a lost Vulkan device, device memory running out, a frame too large for memory or for
// 32-bit offsets, a corrupt shader blob. Each is a saccade::Error, nothing stays allocated, and
// a pipeline or controller made afterwards goes on.
#include <sys/mman.h>

#include <cstdlib>
#include <memory>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "frame_input.hpp"
#include "saccade/attention/attention_controller.hpp"
#include "saccade/attention/aruco_detector.hpp"
#include "saccade/devices.hpp"
#include "vulkan/memory_in_use.hpp"
#include "saccade/error.hpp"
#include "saccade/fovea_pipeline.hpp"
#include "saccade/pipeline.hpp"
#include "soak/soak.hpp"
#include "test_data.hpp"
#include "vulkan/fault_injection.hpp"
#include "vulkan/frame_layout.hpp"
#include "vulkan/gpu.hpp"
#include "vulkan/kernels.hpp"
#include "vulkan/push_constants.hpp"
#include "vulkan/spirv_check.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

using vulkan::FaultSite;
using vulkan::inject_fault;

cv::Mat video_frame(int index) {
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    cv::Mat frame;
    for (int i = 0; i <= index; ++i) video.read(frame);
    return frame;
}

// What a message says, for EXPECT_THAT-free checks.
bool mentions(const std::exception& error, const std::string& part) {
    return std::string(error.what()).find(part) != std::string::npos;
}

class Faults : public test::VulkanTest {
protected:
    void TearDown() override {
        inject_fault(FaultSite::submit, 0);
        inject_fault(FaultSite::allocate, 0);
        VulkanTest::TearDown();
    }
};

TEST_F(Faults, ALostDeviceIsDeviceLostUntilANewPipelineGetsAFreshDevice) {
    const cv::Mat frame = video_frame(10);
    Pipeline pipeline(Config{}, Backend::vulkan);
    const cv::Mat before = pipeline.process(frame).saliency.clone();
    inject_fault(FaultSite::submit, 1);
    try {
        pipeline.process(frame);
        FAIL() << "the injected device loss went unnoticed";
    } catch (const DeviceLost& lost) {
        EXPECT_TRUE(mentions(lost, "VK_ERROR_DEVICE_LOST")) << lost.what();
    }
    // Lost for good: no silent success on a device that lost its work.
    EXPECT_THROW(pipeline.process(frame), DeviceLost);
    Pipeline fresh(Config{}, Backend::vulkan);
    EXPECT_EQ(cv::norm(fresh.process(frame).saliency, before, cv::NORM_INF), 0.0)
        << "a new pipeline gives the maps the lost one gave";
}

TEST_F(Faults, AutoContinuesOnTheCpuWhenTheDeviceIsLostAndSaysSo) {
    const cv::Mat frame = video_frame(10);
    Pipeline pipeline(Config{}, Backend::automatic);
    ASSERT_EQ(pipeline.backend(), Backend::vulkan) << pipeline.notice();
    pipeline.process(frame);
    EXPECT_TRUE(pipeline.notice().empty());
    inject_fault(FaultSite::submit, 1);
    const cv::Mat after = pipeline.process(frame).saliency.clone();
    EXPECT_EQ(pipeline.backend(), Backend::cpu);
    EXPECT_NE(pipeline.notice().find("lost, continuing on the CPU backend"), std::string::npos) << pipeline.notice();
    EXPECT_EQ(pipeline.notice().find('\n'), std::string::npos) << "one line";
    Pipeline cpu(Config{});
    EXPECT_EQ(cv::norm(after, cpu.process(frame).saliency, cv::NORM_INF), 0.0) << "the frame itself ran on the CPU";
    EXPECT_EQ(pipeline.process(frame).frame_index, 1) << "and the next goes on there";
}

// The fovea pipeline shares the fallback: the frame runs again on the CPU, as a first frame.
TEST_F(Faults, AutoFoveaPipelineContinuesOnTheCpuWhenTheDeviceIsLost) {
    Config config;
    config.model = Model::goncalves;
    const cv::Mat frame = video_frame(10);
    FoveaPipeline pipeline(config, Backend::automatic);
    ASSERT_EQ(pipeline.backend(), Backend::vulkan) << pipeline.notice();
    pipeline.process(frame);
    inject_fault(FaultSite::submit, 1);
    const cv::Mat after = pipeline.process(frame).S.clone();
    EXPECT_EQ(pipeline.backend(), Backend::cpu);
    EXPECT_NE(pipeline.notice().find("lost, continuing on the CPU backend"), std::string::npos) << pipeline.notice();
    FoveaPipeline cpu(config);
    EXPECT_EQ(cv::norm(after, cpu.process(frame).S, cv::NORM_INF), 0.0) << "the frame itself ran on the CPU";
    EXPECT_EQ(pipeline.process(frame).frame_index, 1) << "and the next goes on there";
    FoveaPipeline strict(config, Backend::vulkan);
    strict.process(frame);
    inject_fault(FaultSite::submit, 1);
    EXPECT_THROW(strict.process(frame), DeviceLost);
}

// A batch's streams share the device and its one submission: when it is lost, every stream of an
// auto batch goes on on the CPU, starting with the frames the lost submission held.
TEST_F(Faults, AnAutoBatchContinuesEveryStreamOnTheCpuWhenTheDeviceIsLost) {
    const cv::Mat still = video_frame(30);
    PipelineBatch batch(Config{}, 2, Backend::automatic);
    ASSERT_EQ(batch.backend(), Backend::vulkan) << batch.notice();
    batch.process({video_frame(10), still});
    EXPECT_TRUE(batch.notice().empty());
    inject_fault(FaultSite::submit, 1);
    Pipeline first(Config{}), second(Config{});
    for (int i = 0; i < 2; ++i) {
        const cv::Mat frame = video_frame(11 + i);
        const std::vector<const Maps*> maps = batch.process({frame, still});
        EXPECT_EQ(batch.backend(), Backend::cpu);
        const Maps& a = first.process(frame);
        const Maps& b = second.process(still);
        EXPECT_EQ(maps[0]->frame_index, i) << "the beliefs start anew on the CPU with the lost frame";
        EXPECT_EQ(maps[1]->frame_index, i);
        EXPECT_EQ(cv::norm(maps[0]->surprise, a.surprise, cv::NORM_INF), 0.0) << "call " << i << ": stream 0 runs on the CPU";
        EXPECT_EQ(cv::norm(maps[1]->surprise, b.surprise, cv::NORM_INF), 0.0) << "call " << i << ": stream 1 runs on the CPU";
        EXPECT_EQ(cv::norm(maps[1]->saliency, b.saliency, cv::NORM_INF), 0.0) << "call " << i;
    }
    EXPECT_NE(batch.notice().find("lost, continuing on the CPU backend"), std::string::npos) << batch.notice();
    EXPECT_NE(batch.notice().find("VK_ERROR_DEVICE_LOST"), std::string::npos) << "the notice gives the cause";
    EXPECT_EQ(batch.notice().find('\n'), std::string::npos) << "one line";
}

TEST_F(Faults, AVulkanBatchThrowsDeviceLostUntilANewBatchGetsAFreshDevice) {
    const std::vector<cv::Mat> frames{video_frame(10), video_frame(30)};
    PipelineBatch batch(Config{}, 2, Backend::vulkan);
    const cv::Mat before = batch.process(frames)[1]->saliency.clone();
    inject_fault(FaultSite::submit, 1);
    EXPECT_THROW(batch.process(frames), DeviceLost);
    EXPECT_THROW(batch.process(frames), DeviceLost) << "lost for good";
    EXPECT_EQ(batch.backend(), Backend::vulkan);
    EXPECT_TRUE(batch.notice().empty());
    PipelineBatch fresh(Config{}, 2, Backend::vulkan);
    EXPECT_EQ(cv::norm(fresh.process(frames)[1]->saliency, before, cv::NORM_INF), 0.0) << "a new batch gives the same maps";
}

// A device outlives its pipelines until it is lost: made anew for each pipeline, lavapipe's
// threads left 3.3 MiB resident each time, and the world soak (a pipeline per experiment) grew 7 %.
TEST_F(Faults, TheDeviceOutlivesItsPipelinesUntilItIsLost) {
    const cv::Mat frame = video_frame(10);
    std::weak_ptr<vulkan::Gpu> device;
    {
        Pipeline pipeline(Config{}, Backend::vulkan);
        pipeline.process(frame);
        device = vulkan::shared_gpu(-1);
    }
    EXPECT_FALSE(device.expired()) << "the device went with its last pipeline";
    {
        Pipeline pipeline(Config{}, Backend::vulkan);
        EXPECT_EQ(vulkan::shared_gpu(-1), device.lock()) << "a new pipeline gets the same device";
        inject_fault(FaultSite::submit, 1);
        EXPECT_THROW(pipeline.process(frame), DeviceLost);
    }
    Pipeline fresh(Config{}, Backend::vulkan);
    EXPECT_TRUE(device.expired()) << "the lost device is replaced, not kept";
    EXPECT_EQ(fresh.process(frame).frame_index, 0);
}

TEST_F(Faults, TheControllerIsRebuiltAfterALostDeviceAndGoesOn) {
    const auto marker = std::make_shared<ArucoDetector>(ArucoDetectorConfig{});
    const std::vector<TaskTarget> task{{"marker", marker, 0}};
    AttentionController controller(HostConfig{}, task, Pipeline(Config{}, Backend::vulkan));
    const cv::Mat frame = video_frame(3);
    EXPECT_EQ(controller.step(frame).frame, 0);
    inject_fault(FaultSite::submit, 1);
    EXPECT_THROW(controller.step(frame), DeviceLost);
    AttentionController rebuilt(HostConfig{}, task, Pipeline(Config{}, Backend::vulkan));
    for (long i = 0; i < 3; ++i) {
        const Decision d = rebuilt.step(video_frame(4 + static_cast<int>(i)));
        EXPECT_EQ(d.frame, i);
        EXPECT_EQ(d.state, State::BU_s);
        // Surprise is 0 on a first frame: from the second on it points somewhere.
        if (i > 0) EXPECT_TRUE(d.foa.has_value()) << "frame " << i << ": bottom-up attention picks no region";
    }
}

// The staged path makes two allocations per frame size (the arena and its mirror): the second
// failing must free the first.
TEST_F(Faults, DeviceMemoryRunningOutIsAnErrorThatLeavesNothingAllocated) {
    setenv("SACCADE_VK_STAGING", "1", 1);
    const cv::Mat frame = video_frame(0);
    Pipeline pipeline(Config{}, Backend::vulkan);
    const std::uint64_t before = vulkan::memory_in_use();
    for (long nth : {1, 2}) {
        inject_fault(FaultSite::allocate, nth);
        try {
            pipeline.process(frame);
            ADD_FAILURE() << "allocation " << nth << ": the injected failure went unnoticed";
        } catch (const Error& error) {
            EXPECT_TRUE(mentions(error, "VK_ERROR_OUT_OF_DEVICE_MEMORY")) << error.what();
        }
        EXPECT_EQ(vulkan::memory_in_use(), before) << "allocation " << nth << " failed: nothing may stay allocated";
    }
    const Maps& maps = pipeline.process(frame);
    EXPECT_EQ(maps.input_size, frame.size()) << "the same pipeline goes on once memory is there";
    EXPECT_GT(vulkan::memory_in_use(), before);
    unsetenv("SACCADE_VK_STAGING");
}

// A frame header over untouched, unreserved pages: 10^10 grey pixels (10 GB of address space,
// no memory) whose maps would need far more memory than any machine that runs this has.
TEST(FrameFaults, AFrameTooLargeForMemoryIsRefusedBeforeAnythingIsAllocated) {
    const int side = 100000;
    const std::size_t bytes = static_cast<std::size_t>(side) * side;
    void* pages = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    ASSERT_NE(pages, MAP_FAILED);
    const cv::Mat huge(side, side, CV_8UC1, pages);
    Pipeline pipeline(Config{});
    try {
        pipeline.process(huge);
        ADD_FAILURE() << "a 100000×100000 frame was accepted";
    } catch (const Error& error) {
        EXPECT_TRUE(mentions(error, "needs about")) << error.what();
        EXPECT_TRUE(mentions(error, "MiB for its maps")) << error.what();
    }
    munmap(pages, bytes);
    EXPECT_EQ(pipeline.process(video_frame(0)).frame_index, 0) << "the pipeline goes on with a frame that fits";
}

// working_bytes_per_pixel, the figure max_frame_pixels() rests on, holds on both backends for a
// 1920×1080 frame: the device memory and, on the CPU, what malloc handed out, both counted
// exactly (the resident set would add the thread pool's start and page-rounding noise).
TEST_F(Faults, TheMapsOfAFrameTakeAtMostWorkingBytesPerPixel) {
    cv::Mat frame;
    cv::resize(video_frame(0), frame, {1920, 1080});
    const double pixels = static_cast<double>(frame.total());
    Pipeline vulkan(Config{}, Backend::vulkan);
    const auto device_before = static_cast<double>(vulkan::memory_in_use());
    vulkan.process(frame);
    const double device_per_pixel = (static_cast<double>(vulkan::memory_in_use()) - device_before) / pixels;
    EXPECT_LE(device_per_pixel, working_bytes_per_pixel);
    EXPECT_GE(device_per_pixel, 4 + 16.0 / 4) << "the frame's word per pixel and level 1's vec4s at least";
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "AddressSanitizer's allocator replaces glibc's: mallinfo2 does not count it";
#endif
    const auto heap_before = static_cast<double>(soak::heap_bytes());
    Pipeline cpu(Config{});
    cpu.process(frame);
    const double heap_per_pixel = (static_cast<double>(soak::heap_bytes()) - heap_before) / pixels;
    EXPECT_LE(heap_per_pixel, working_bytes_per_pixel);
    EXPECT_GE(heap_per_pixel, working_bytes_per_pixel * 3 / 4) << "the figure is not loose either";
}

TEST(FrameFaults, AFrameBeyondThirtyTwoBitOffsetsIsRefusedByTheDeviceLayout) {
    EXPECT_THROW(vulkan::FrameLayout(Config{}, {70000, 70000}), Error);
    const vulkan::FrameLayout fits(Config{}, {640, 480});
    EXPECT_GT(fits.total, 4u * 320 * 240) << "the pyramid's level 1 alone is a plane of vec4s";
}

TEST(ShaderBlobs, EveryEmbeddedShaderPassesTheCheck) {
    for (std::size_t k = 0; k < vulkan::kernel_count; ++k)
        EXPECT_NO_THROW(vulkan::check_spirv(vulkan::spirv(static_cast<vulkan::Kernel>(k)), vulkan::kernel_names[k]))
            << vulkan::kernel_names[k];
}

// The dispatches divide by the workgroup sizes the shaders declare, and push structs as large as
// their push-constant blocks: both read from their SPIR-V.
TEST(ShaderBlobs, GiveTheWorkgroupSizeAndPushConstantBlockTheShaderDeclares) {
    const auto size_of = [](vulkan::Kernel kernel) { return vulkan::local_size(vulkan::spirv(kernel), "kernel"); };
    const vulkan::LocalSize tile = size_of(vulkan::Kernel::center_surround);  // local_size_x = 16, local_size_y = 16
    EXPECT_EQ(std::tuple(tile.x, tile.y, tile.z), std::tuple(16u, 16u, 1u));
    const vulkan::LocalSize row = size_of(vulkan::Kernel::channels);  // local_size_x = 256
    EXPECT_EQ(std::tuple(row.x, row.y, row.z), std::tuple(256u, 1u, 1u));
    const vulkan::LocalSize block = size_of(vulkan::Kernel::pyr_down);  // local_size_x = 8, local_size_y = 2
    EXPECT_EQ(std::tuple(block.x, block.y, block.z), std::tuple(8u, 2u, 1u));
    // The push-constant blocks as the C++ structs lay them out (src/vulkan/push_constants.hpp).
    EXPECT_EQ(vulkan::push_constant_bytes(vulkan::spirv(vulkan::Kernel::across_scale_sum), "across_scale_sum"),
              sizeof(vulkan::AcrossScaleSumParams));
    EXPECT_EQ(vulkan::push_constant_bytes(vulkan::spirv(vulkan::Kernel::center_surround), "center_surround"),
              sizeof(vulkan::CenterSurroundParams));
    // Without its OpExecutionMode LocalSize (here turned into another mode) a module is refused.
    const auto original = vulkan::spirv(vulkan::Kernel::pyr_down);
    std::vector<uint32_t> code(original.begin(), original.end());
    for (std::size_t at = 5; at < code.size(); at += code[at] >> 16)
        if ((code[at] & 0xffff) == 16 && code[at + 2] == 17) code[at + 2] = 18;  // LocalSizeHint
    try {
        vulkan::local_size(code, "pyr_down");
        ADD_FAILURE() << "accepted without a workgroup size";
    } catch (const Error& error) {
        EXPECT_TRUE(mentions(error, "pyr_down declares no literal workgroup size")) << error.what();
    }
}

TEST(ShaderBlobs, AMissingTruncatedOrCorruptBlobIsAnErrorNamingTheShader) {
    const auto original = vulkan::spirv(vulkan::Kernel::gabor_rows);
    const std::vector<uint32_t> good(original.begin(), original.end());
    const auto expect_refused = [](const std::vector<uint32_t>& code, const std::string& why) {
        try {
            vulkan::check_spirv(code, "gabor_rows");
            ADD_FAILURE() << why << ": accepted";
        } catch (const Error& error) {
            EXPECT_TRUE(mentions(error, "the embedded shader gabor_rows is corrupt")) << error.what();
            EXPECT_TRUE(mentions(error, why)) << error.what();
        }
    };
    expect_refused({}, "less than a SPIR-V header");
    std::vector<uint32_t> bad = good;
    bad[0] ^= 1;
    expect_refused(bad, "no SPIR-V magic number");
    bad = good;
    bad[5] |= 0xffffu << 16;  // the first instruction claims 65535 words
    expect_refused(bad, "runs past the end");
    // Cut inside an instruction of several words in the second half (where the functions are).
    std::size_t cut = 5;
    while (cut < good.size() / 2 || (good[cut] >> 16) < 2) cut += good[cut] >> 16;
    expect_refused({good.begin(), good.begin() + static_cast<long>(cut) + 1}, "runs past the end (truncated)");
    bad = good;
    bad[1] = 0x00010600;
    expect_refused(bad, "newer than 1.3");
}

}  // namespace
}  // namespace saccade
