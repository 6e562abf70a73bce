// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The Vulkan backend end to end through saccade::Pipeline, against the CPU backend: S and LS
// correlate ≥ 0.999 and give the same first five attended locations; a 30-frame video; bad
// input; frame size changes; backend selection and its errors.
//
// The backends are not bit for bit equal (cv::pyrDown's and cv::filter2D's SIMD summation order
// is not the shaders'), and N(·) is discontinuous in its input: a last-bit difference between
// two neighbours can add or remove a local maximum and move m̄, and with it a whole normalised
// map, by up to a few per cent (seen with a frame shifted in by cv::warpAffine, whose black
// border leaves near-flat maps). Hence correlations here, not pixel tolerances.
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "pass_table.hpp"
#include "pipeline_checks.hpp"
#include "saccade/devices.hpp"
#include "saccade/saccade.hpp"
#include "test_data.hpp"
#include "vulkan/gpu.hpp"
#include "vulkan/kernels.hpp"
#include "vulkan/vulkan_engine.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

using test::correlation;

class VulkanPipeline : public test::VulkanTest {};

cv::Mat sample(const std::string& name, cv::Size size) {
    cv::Mat image = cv::imread(test::data_file(name).string(), cv::IMREAD_COLOR), resized;
    cv::resize(image, resized, size, 0, 0, cv::INTER_AREA);
    return resized;
}

void expect_same_fixations(const cv::Mat& cpu_map, const cv::Mat& vulkan_map, cv::Size input) {
    const auto cpu = attend(cpu_map, input, 5), gpu = attend(vulkan_map, input, 5);
    ASSERT_EQ(cpu.size(), gpu.size());
    for (std::size_t i = 0; i < cpu.size(); ++i)
        EXPECT_EQ(cpu[i].position, gpu[i].position) << "fixation " << i << ": " << cpu[i].value << " " << gpu[i].value
                                                    << (i + 1 < cpu.size() ? " next " + std::to_string(cpu[i + 1].value) : "");
}

// A process whose first Vulkan instance ran without the validation layer (so without its
// debug-utils functions) can make one with it later: the messenger's functions were null.
TEST(VulkanInstance, WithValidationAfterOneWithout) {
    const char* before = std::getenv("SACCADE_VK_VALIDATION");
    const std::string saved = before ? before : "";
    unsetenv("SACCADE_VK_VALIDATION");
    { const vulkan::Instance without; }
    setenv("SACCADE_VK_VALIDATION", "1", 1);
    const long messages = vulkan::validation_message_count();
    { const vulkan::Instance with; }
    EXPECT_EQ(vulkan::validation_message_count(), messages);
    if (before) setenv("SACCADE_VK_VALIDATION", saved.c_str(), 1);
    else unsetenv("SACCADE_VK_VALIDATION");
}

TEST_F(VulkanPipeline, SaliencyAndSurpriseMatchTheCpuBackend) {
    for (const std::string name : {"fruits.jpg", "smarties.png"})
        for (const cv::Size size : {cv::Size(640, 480), cv::Size(641, 479), cv::Size(333, 257)}) {
            Pipeline cpu(Config{}, Backend::cpu), gpu(Config{}, Backend::vulkan);
            const cv::Mat image = sample(name, size);
            // A second frame in which an object appears, so that LS is not all zero.
            cv::Mat appeared = image.clone();
            cv::circle(appeared, {size.width / 3, 2 * size.height / 3}, size.height / 12, {40, 220, 40}, cv::FILLED);
            cpu.process(image);
            gpu.process(image);
            const Maps& a = cpu.process(appeared);
            const Maps& b = gpu.process(appeared);
            EXPECT_GE(correlation(a.saliency, b.saliency), 0.999) << name << " " << size;
            EXPECT_GE(correlation(a.surprise, b.surprise), 0.999) << name << " " << size;
            for (int f = 0; f < feature_count; ++f) EXPECT_GE(correlation(a.conspicuity[f], b.conspicuity[f]), 0.999);
            {
                SCOPED_TRACE(name + " S");
                expect_same_fixations(a.saliency, b.saliency, size);
            }
            SCOPED_TRACE(name + " LS");
            expect_same_fixations(a.surprise, b.surprise, size);
        }
}

// New weights re-record the commands: the maps are then those of a pipeline configured with them.
TEST_F(VulkanPipeline, SetWeightsActsAsConfiguredWeights) {
    const cv::Mat image = sample("fruits.jpg", {640, 480});
    const WeightsConfig orientation_only{.intensity = 0, .color = 0, .orientation = 1};
    Config biased_config;
    biased_config.weights = orientation_only;
    Pipeline gpu(Config{}, Backend::vulkan), biased(biased_config, Backend::vulkan);
    const cv::Mat before = gpu.process(image).saliency.clone();
    gpu.set_weights(orientation_only);
    const cv::Mat after = gpu.process(image).saliency.clone();
    EXPECT_EQ(cv::norm(after, biased.process(image).saliency, cv::NORM_INF), 0.0);
    EXPECT_GT(cv::norm(after, before, cv::NORM_INF), 0.01);
}

TEST_F(VulkanPipeline, SurpriseOverThirtyVideoFrames) {
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    ASSERT_TRUE(video.isOpened());
    Pipeline cpu(Config{}, Backend::cpu), gpu(Config{}, Backend::vulkan);
    cv::Mat frame;
    for (int i = 0; i < 30; ++i) {
        ASSERT_TRUE(video.read(frame));
        const Maps& a = cpu.process(frame);
        const Maps& b = gpu.process(frame);
        EXPECT_EQ(b.frame_index, i);
        if (i == 0) {
            EXPECT_EQ(cv::countNonZero(b.surprise), 0);
            continue;
        }
        EXPECT_GE(correlation(a.surprise, b.surprise), 0.999) << "frame " << i;
        EXPECT_GE(correlation(a.saliency, b.saliency), 0.999) << "frame " << i;
    }
}

TEST_F(VulkanPipeline, KeepFeaturesDownloadsTheFeatureMaps) {
    Pipeline cpu(Config{}, Backend::cpu, {.keep_features = true}), gpu(Config{}, Backend::vulkan, {.keep_features = true});
    const cv::Mat image = sample("fruits.jpg", {640, 480});
    const Maps& a = cpu.process(image);
    const Maps& b = gpu.process(image);
    ASSERT_EQ(a.features.size(), 54u);
    ASSERT_EQ(b.features.size(), a.features.size());
    for (std::size_t k = 0; k < a.features.size(); ++k) {
        EXPECT_EQ(a.features[k].name, b.features[k].name);
        EXPECT_EQ(a.features[k].center, b.features[k].center);
        EXPECT_EQ(a.features[k].surround, b.features[k].surround);
        EXPECT_GE(correlation(a.features[k].map, b.features[k].map), 0.999) << a.features[k].name;
    }
}

void expect_same_feature_maps(const Config& config) {
    Pipeline cpu(config, Backend::cpu, {.keep_features = true}), gpu(config, Backend::vulkan, {.keep_features = true});
    const cv::Mat image = sample("smarties.png", {333, 257});
    const Maps& a = cpu.process(image);
    const Maps& b = gpu.process(image);
    ASSERT_EQ(b.features.size(), a.features.size());
    for (std::size_t k = 0; k < a.features.size(); ++k) {
        EXPECT_EQ(a.features[k].name, b.features[k].name);
        EXPECT_GE(correlation(a.features[k].map, b.features[k].map), 0.999) << a.features[k].name;
    }
    EXPECT_GE(correlation(a.saliency, b.saliency), 0.999);
}

// Not the default four orientations: the Gabor pass works on θ in fours, the last group padded.
TEST_F(VulkanPipeline, SixOrientationsMatchTheCpuBackend) {
    Config config;
    config.gabor.orientations = 6;
    expect_same_feature_maps(config);
}

// The largest Gabor kernel: its weights reach shared memory in several chunks of rows.
TEST_F(VulkanPipeline, LargestGaborKernelMatchesTheCpuBackend) {
    Config config;
    config.gabor.size = 31;
    config.gabor.sigma = 6;
    config.gabor.wavelength = 12;
    expect_same_feature_maps(config);
}

TEST_F(VulkanPipeline, FrameSizeChangeReallocatesAndRestartsTheBeliefs) {
    Pipeline cpu(Config{}, Backend::cpu), gpu(Config{}, Backend::vulkan);
    for (const cv::Size size : {cv::Size(640, 480), cv::Size(333, 257), cv::Size(333, 257), cv::Size(641, 479)}) {
        const cv::Mat image = sample("smarties.png", size);
        const Maps& a = cpu.process(image);
        const Maps& b = gpu.process(image);
        EXPECT_EQ(b.input_size, size);
        EXPECT_EQ(b.saliency.size(), a.saliency.size());
        EXPECT_EQ(b.frame_index, a.frame_index);
        EXPECT_GE(correlation(a.saliency, b.saliency), 0.999) << size;
        EXPECT_GE(correlation(a.surprise, b.surprise), 0.999) << size;
    }
}

TEST_F(VulkanPipeline, ResetForgetsTheBeliefs) {
    Pipeline gpu(Config{}, Backend::vulkan);
    test::expect_reset_forgets_the_beliefs(gpu, sample("fruits.jpg", {333, 257}));
}

// Two streams with their own beliefs in one submission give exactly what two pipelines give.
TEST_F(VulkanPipeline, TwoStreamsInOneBatchEqualTwoSingleRuns) {
    PipelineBatch batch(Config{}, 2, Backend::vulkan);
    EXPECT_EQ(batch.backend(), Backend::vulkan);
    Pipeline first(Config{}, Backend::vulkan), second(Config{}, Backend::vulkan);
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    const cv::Mat still = sample("fruits.jpg", {333, 257});
    cv::Mat frame;
    for (int i = 0; i < 4; ++i) {
        ASSERT_TRUE(video.read(frame));
        const std::vector<const Maps*> maps = batch.process({frame, still});
        ASSERT_EQ(maps.size(), 2u);
        const Maps& a = first.process(frame);
        const Maps& b = second.process(still);
        EXPECT_EQ(maps[0]->frame_index, a.frame_index);
        EXPECT_EQ(cv::norm(maps[0]->saliency, a.saliency, cv::NORM_INF), 0.0) << "frame " << i;
        EXPECT_EQ(cv::norm(maps[0]->surprise, a.surprise, cv::NORM_INF), 0.0) << "frame " << i;
        EXPECT_EQ(cv::norm(maps[1]->saliency, b.saliency, cv::NORM_INF), 0.0) << "frame " << i;
        EXPECT_EQ(cv::norm(maps[1]->surprise, b.surprise, cv::NORM_INF), 0.0) << "frame " << i;
    }
}

TEST_F(VulkanPipeline, BatchRefusesAWrongFrameCountAndBadFrames) {
    PipelineBatch batch(Config{}, 2, Backend::vulkan);
    const cv::Mat still = sample("fruits.jpg", {333, 257});
    EXPECT_THROW(batch.process({still}), Error);
    try {
        batch.process({still, cv::Mat()});
        ADD_FAILURE() << "no error for an empty frame";
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("stream 1"), std::string::npos) << error.what();
    }
    EXPECT_THROW(PipelineBatch(Config{}, 0, Backend::vulkan), Error);
}

// The staged path of discrete GPUs (device-local arena, host-visible mirror, copies) gives
// exactly the maps of the directly mapped arena.
TEST_F(VulkanPipeline, StagedArenaGivesTheSameMaps) {
    vulkan::VulkanEngine direct(Config{}, {.keep_features = true}), staged(Config{}, {.keep_features = true});
    cv::VideoCapture video(test::data_file("vtest.avi").string());
    cv::Mat frame;
    for (int i = 0; i < 3 && video.read(frame); ++i) {
        const Maps& a = direct.process(frame);
        setenv("SACCADE_VK_STAGING", "1", 1);  // read when the arena is allocated, at the first frame
        const Maps& b = staged.process(frame);
        unsetenv("SACCADE_VK_STAGING");
        EXPECT_FALSE(direct.staged());  // lavapipe's memory is unified
        EXPECT_TRUE(staged.staged());
        EXPECT_EQ(cv::norm(a.saliency, b.saliency, cv::NORM_INF), 0.0) << "frame " << i;
        EXPECT_EQ(cv::norm(a.surprise, b.surprise, cv::NORM_INF), 0.0) << "frame " << i;
        for (int f = 0; f < feature_count; ++f) EXPECT_EQ(cv::norm(a.conspicuity[f], b.conspicuity[f], cv::NORM_INF), 0.0);
        ASSERT_EQ(a.features.size(), b.features.size());
        for (std::size_t k = 0; k < a.features.size(); ++k)
            EXPECT_EQ(cv::norm(a.features[k].map, b.features[k].map, cv::NORM_INF), 0.0) << a.features[k].name;
    }
}

TEST_F(VulkanPipeline, ReportsTheDeviceTimeOfEveryPass) {
    Pipeline gpu(Config{}, Backend::vulkan);
    const Maps& maps = gpu.process(sample("fruits.jpg", {333, 257}));
    ASSERT_EQ(maps.pass_times.size(), itti_passes.size());  // lavapipe has timestamps
    for (std::size_t i = 0; i < itti_passes.size(); ++i) {
        EXPECT_EQ(maps.pass_times[i].pass, pass_name(itti_passes[i]));
        EXPECT_GE(maps.pass_times[i].ms, 0.0);
    }
}

TEST_F(VulkanPipeline, StatesTheDeviceMemoryOfAStream) {
    Pipeline gpu(Config{}, Backend::vulkan), cpu(Config{}, Backend::cpu);
    EXPECT_EQ(gpu.device_memory_bytes(), 0u) << "allocated at the first frame";
    gpu.process(sample("fruits.jpg", {333, 257}));
    const std::size_t small = gpu.device_memory_bytes();
    EXPECT_GT(small, 333u * 257u * 3u * 4u) << "at least the float (I, RG, BY) planes of level 0";
    gpu.process(sample("fruits.jpg", {640, 480}));
    EXPECT_GT(gpu.device_memory_bytes(), small);
    cpu.process(sample("fruits.jpg", {640, 480}));
    EXPECT_EQ(cpu.device_memory_bytes(), 0u);
}

TEST_F(VulkanPipeline, BadInputThrows) {
    Pipeline gpu(Config{}, Backend::vulkan);
    EXPECT_THROW(gpu.process(cv::Mat()), Error);
    EXPECT_THROW(gpu.process(cv::Mat(50, 100, CV_8UC3, cv::Scalar::all(0))), Error);  // under 64 pixels a side
    EXPECT_THROW(gpu.process(cv::Mat(480, 640, CV_32FC3, cv::Scalar::all(0))), Error);
    EXPECT_NO_THROW(gpu.process(sample("fruits.jpg", {333, 257})));  // still works afterwards
}

// A frame whose planes exceed the device's largest storage buffer is an error that says so, and
// the pipeline still works for the next frame.
TEST_F(VulkanPipeline, AFrameTooLargeForTheDeviceIsAnError) {
    vulkan::VulkanEngine engine(Config{}, {});
    const uint64_t limit = engine.context().properties().limits.maxStorageBufferRange;
    cv::Size size(4000, 3000);
    while (uint64_t{vulkan::FrameLayout(Config{}, size).total} * 4 <= limit) size *= 2;
    ASSERT_LE(size.area(), 16000 * 12000) << "the device's storage buffers are too large to exceed here";
    try {
        engine.process(cv::Mat(size, CV_8UC3, cv::Scalar::all(90)));
        ADD_FAILURE() << "no error for a frame of " << size;
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("storage buffer"), std::string::npos) << error.what();
    }
    EXPECT_NO_THROW(engine.process(sample("fruits.jpg", {333, 257})));
}

TEST_F(VulkanPipeline, AutomaticTakesTheVulkanDevice) {
    Pipeline pipeline(Config{}, Backend::automatic);
    EXPECT_EQ(pipeline.backend(), Backend::vulkan);
    EXPECT_EQ(pipeline.notice(), "");
    EXPECT_EQ(Pipeline(Config{}, Backend::cpu).backend(), Backend::cpu);
}

TEST_F(VulkanPipeline, ListsTheDevicesWithOneDefault) {
    const auto devices = list_vulkan_devices();
    ASSERT_FALSE(devices.empty());
    EXPECT_EQ(std::count_if(devices.begin(), devices.end(), [](const DeviceInfo& d) { return d.chosen_by_default; }), 1);
    for (const DeviceInfo& device : devices) {
        EXPECT_FALSE(device.name.empty());
        EXPECT_GT(device.max_workgroup_invocations, 0u);
    }
}

TEST_F(VulkanPipeline, NoUsableDeviceIsAnErrorForVulkanAndANoticeForAutomatic) {
    const int missing = static_cast<int>(list_vulkan_devices().size());
    EXPECT_THROW(Pipeline(Config{}, Backend::vulkan, {.device = missing}), Error);
    setenv("SACCADE_VK_DEVICE", std::to_string(missing).c_str(), 1);
    try {
        Pipeline(Config{}, Backend::vulkan);
        ADD_FAILURE() << "no error for SACCADE_VK_DEVICE=" << missing;
    } catch (const Error& error) {
        EXPECT_NE(std::string(error.what()).find("SACCADE_VK_DEVICE"), std::string::npos) << error.what();
    }
    Pipeline fallback(Config{}, Backend::automatic);
    unsetenv("SACCADE_VK_DEVICE");
    EXPECT_EQ(fallback.backend(), Backend::cpu);
    EXPECT_NE(fallback.notice().find("CPU"), std::string::npos) << fallback.notice();
}

// A device compiles the kernels of the models that run on it, and no others.
TEST_F(VulkanPipeline, EachModelCompilesOnlyItsOwnKernels) {
    // A device of its own, which no other test's pipeline has used: the default one, named by
    // SACCADE_VK_DEVICE (shared_gpu keeps one device per way of naming it).
    setenv("SACCADE_VK_DEVICE", std::to_string(vulkan_device().index).c_str(), 1);
    const auto gpu = vulkan::shared_gpu(-1);
    const auto created = [&] {
        std::vector<std::string_view> names;
        for (std::size_t k = 0; k < vulkan::kernel_count; ++k)
            if (gpu->kernels.created(static_cast<vulkan::Kernel>(k))) names.push_back(vulkan::kernel_names[k]);
        return names;
    };
    EXPECT_TRUE(created().empty());
    Config goncalves;
    goncalves.model = Model::goncalves;
    const cv::Mat frame = sample("fruits.jpg", {640, 480});
    FoveaPipeline fovea(goncalves, Backend::vulkan);
    fovea.process(frame);
    EXPECT_EQ(created(), (std::vector<std::string_view>{"disparity", "fovea", "fovea_saliency", "gaussian_derivatives"}));
    Pipeline itti(Config{}, Backend::vulkan);
    itti.process(frame);
    unsetenv("SACCADE_VK_DEVICE");
    EXPECT_EQ(created().size(), vulkan::kernel_count - 1) << "every kernel but the test-only probe";
    EXPECT_FALSE(gpu->kernels.created(vulkan::Kernel::special_functions_probe));
}

}  // namespace
}  // namespace saccade
