// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// Pop-out with the stimuli of the literature (Treisman's search arrays, as Itti & Koch 2000 use
// them): a red bar among green ones, a green bar among red ones, an odd orientation and an odd
// intensity, on black and on grey, the singleton at a random place of the array. The first
// attended location falls on the singleton, on both backends. The goncalves model, which has no
// colour or orientation features, fixates the odd intensity within its first 5 shifts.
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "saccade/attention/fovea_attention.hpp"
#include "goncalves_test_support.hpp"
#include "saccade/saccade.hpp"
#include "search_arrays.hpp"
#include "vulkan_test_support.hpp"

namespace saccade {
namespace {

using namespace test;

constexpr unsigned arrays_per_stimulus = 10;

// Every stimulus's arrays: the first fixation on the singleton (SearchArray::on_singleton) in at
// least 95 % of them in all, and in most of each stimulus's.
void expect_pop_out(Backend backend) {
    Pipeline pipeline(Config{}, backend);
    unsigned hits = 0, arrays = 0;
    std::string misses;
    for (const Stimulus& stimulus : stimuli) {
        unsigned stimulus_hits = 0;
        for (unsigned seed = 1; seed <= arrays_per_stimulus; ++seed) {
            const SearchArray array = make_array(stimulus, seed);
            pipeline.reset();
            const Maps& maps = pipeline.process(array.image);
            const auto fixations = attend(maps, maps.saliency, 1);
            ASSERT_EQ(fixations.size(), 1u);
            const bool hit = array.on_singleton(fixations[0].position);
            stimulus_hits += hit;
            if (!hit)
                misses += "\n" + stimulus.name + ", seed " + std::to_string(seed) + ": attended (" +
                          std::to_string(fixations[0].position.x) + ", " + std::to_string(fixations[0].position.y) +
                          "), singleton at (" + std::to_string(array.singleton.x) + ", " + std::to_string(array.singleton.y) + ")";
        }
        EXPECT_GE(stimulus_hits, arrays_per_stimulus * 8 / 10) << stimulus.name << misses;
        hits += stimulus_hits;
        arrays += arrays_per_stimulus;
    }
    EXPECT_GE(hits, arrays * 95 / 100) << hits << " of " << arrays << " arrays" << misses;
}

// The goncalves model with its default profile, from a fovea at the image centre: the bright bar
// among dim ones fixated within 5 shifts of attention in at least 95 % of the arrays. (When the
// fixation was the maximum of S over every level, the finest levels around the fovea's centre
// won, and this held in 4 of the 20.)
void expect_goncalves_pop_out(Backend backend) {
    const Config config = goncalves_config();
    const TaskWeights weights = config.goncalves.profiles[config.goncalves.profile];
    unsigned hits = 0, arrays = 0;
    std::string misses;
    for (const Stimulus& stimulus : stimuli) {
        if (stimulus.singleton.colour != white || stimulus.singleton.angle != stimulus.distractor.angle) continue;
        for (unsigned seed = 1; seed <= arrays_per_stimulus; ++seed, ++arrays) {
            const SearchArray array = make_array(stimulus, seed);
            FoveaPipeline pipeline(config, backend);
            FoveaAttention attention(config.goncalves);
            bool hit = false;
            for (int shift = 0; shift < 5 && !hit; ++shift)
                hit = array.on_singleton(attention.attend(pipeline.process(array.image, attention.inputs(weights))).position);
            hits += hit;
            if (!hit) misses += "\n" + stimulus.name + ", seed " + std::to_string(seed);
        }
    }
    ASSERT_EQ(arrays, 2 * arrays_per_stimulus) << "bright among dim, on black and on grey";
    EXPECT_GE(hits, arrays * 95 / 100) << hits << " of " << arrays << " arrays" << misses;
    std::cout << "the bright bar fixated within 5 shifts in " << hits << " of " << arrays << " arrays\n";
}

TEST(PopOut, CanonicalSingletonsOnTheCpu) { expect_pop_out(Backend::cpu); }
TEST(PopOut, GoncalvesFixatesTheBrightBarOnTheCpu) { expect_goncalves_pop_out(Backend::cpu); }

class VulkanPopOut : public test::VulkanTest {};

TEST_F(VulkanPopOut, CanonicalSingletonsOnVulkan) { expect_pop_out(Backend::vulkan); }
TEST_F(VulkanPopOut, GoncalvesFixatesTheBrightBarOnVulkan) { expect_goncalves_pop_out(Backend::vulkan); }

}  // namespace
}  // namespace saccade
