// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
// The Vulkan arena's layout: no two planes that are live at the same time share a word, and the
// words of a pyramid level that is dead are reused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "saccade/config.hpp"
#include "vulkan/frame_layout.hpp"

namespace saccade {
namespace {

using vulkan::FrameLayout;
using vulkan::PlaneReuse;

// A plane and the step of the frame that first writes it: 0 for what is uploaded or kept from
// frame to frame, l for pyramid level l (channels, then pyr_down), `levels` for the passes after
// the pyramid.
struct Span {
    std::string name;
    uint64_t begin, words;
    int step;
    int level = -1;  // pyramid levels only
    bool overlaps(const Span& other) const { return begin < other.begin + other.words && other.begin < begin + words; }
};

// Every plane of the layout with its extent, computed here from the sizes and not from the
// offsets, so that a plane laid out too short is caught as an overlap.
std::vector<Span> spans(const FrameLayout& l) {
    const uint64_t groups = static_cast<uint64_t>(l.orientation_groups), map = l.map_words(l.map_level);
    const auto theta = static_cast<uint64_t>(l.orientations);
    const int after = static_cast<int>(l.sizes.size());
    std::vector<Span> s{
        {"feature table", l.feature_table, vulkan::entry_words * static_cast<uint64_t>(l.feature_count), 0},
        {"frame", l.frame, l.plane_words(0), 0},
        {"N previous", l.n_previous, map, 0},
        {"alpha", l.alpha, map, 0},
        {"beta", l.beta, map, 0},
        {"orientation sums", l.orientation_sums, theta * map, after},
        {"saliency scratch", l.saliency_scratch, 3 * map, after},
        {"conspicuity", l.conspicuity, 3 * map, after},
        {"saliency", l.saliency, map, after},
        {"surprise", l.surprise, map, after},
    };
    if (l.blur_reach >= 0) s.push_back({"blur taps", l.blur_taps, static_cast<uint64_t>(l.blur_reach) + 1, 0});
    if (l.iterative_block != 0) {
        s.push_back({"iterative block", l.iterative_block, vulkan::iterative_block_words, 0});
        s.push_back({"excitation taps", l.excitation_taps, static_cast<uint64_t>(l.excitation_reach) + 1, 0});
        s.push_back({"inhibition taps", l.inhibition_taps, static_cast<uint64_t>(l.inhibition_reach) + 1, 0});
        s.push_back({"iterative scratch", l.iterative_scratch, 2 * static_cast<uint64_t>(l.feature_count) * ((map + 3) / 4 * 4), after});
    }
    for (int level = 0; level < after; ++level) {
        if (level > 0 || l.level0_on_device)
            s.push_back({"pyramid " + std::to_string(level), l.pyramid[level], 4 * l.plane_words(level), level, level});
        if (level < l.first_gabor_level) continue;
        s.push_back({"gabor rows " + std::to_string(level), l.gabor_rows[level], (8 * groups + 1) * l.plane_words(level), after});
        s.push_back({"gabor " + std::to_string(level), l.gabor[level], 4 * groups * l.plane_words(level), after});
    }
    for (int k = 0; k < l.feature_count; ++k) {
        const int c = l.pairs[k % l.pairs.size()].center;
        s.push_back({"feature " + std::to_string(k), l.features[k], l.map_words(c), after});
        for (int level = std::min(c + 1, l.map_level); level <= l.map_level; ++level)
            s.push_back({"feature " + std::to_string(k) + " at level " + std::to_string(level), l.chain_plane(k, level),
                         l.map_words(level), after});
    }
    return s;
}

// Pyramid level r that no centre is at is last read when level r + 1 is made: a plane first
// written after that may share its words.
bool may_share(const FrameLayout& l, const Span& a, const Span& b) {
    const auto dead = [&](const Span& level, const Span& other) {
        return level.level >= 0 && level.level < l.first_gabor_level && other.step >= level.level + 2;
    };
    return dead(a, b) || dead(b, a);
}

// "a / b" for each pair of planes that share words; with `reuse`, other than those that may.
std::vector<std::string> overlaps(const FrameLayout& l, bool reuse) {
    const std::vector<Span> s = spans(l);
    std::vector<std::string> found;
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t j = i + 1; j < s.size(); ++j)
            if (s[i].overlaps(s[j]) && !(reuse && may_share(l, s[i], s[j]))) found.push_back(s[i].name + " / " + s[j].name);
    return found;
}

// The end of the last plane, on a whole vec4 as every plane's.
uint64_t end_of(const FrameLayout& l) {
    uint64_t end = 0;
    for (const Span& span : spans(l)) end = std::max(end, span.begin + span.words);
    return (end + 3) / 4 * 4;
}

const std::vector<cv::Size> sizes{{1920, 1080}, {641, 479}, {259, 194}, {64, 64}};

TEST(FrameLayout, WithoutReuseNoTwoPlanesShareAWord) {
    Config iterative;
    iterative.normalize.method = NormalizeMethod::iterative;
    for (const Config& config : {Config{}, iterative})
    for (const cv::Size size : sizes) {
        const FrameLayout l(config, size, PlaneReuse::none);
        EXPECT_EQ(overlaps(l, false), std::vector<std::string>{}) << size;
        EXPECT_EQ(l.total, end_of(l)) << size;
    }
}

TEST(FrameLayout, PlanesShareWordsOnlyWithALevelThatIsDead) {
    Config first_centre_3;
    first_centre_3.feature_maps.centers = {3};
    for (const Config& config : {Config{}, first_centre_3})
    for (const cv::Size size : sizes) {
        const FrameLayout reused(config, size), kept(config, size, PlaneReuse::none);
        EXPECT_EQ(overlaps(reused, true), std::vector<std::string>{}) << size;
        EXPECT_EQ(reused.total, end_of(reused)) << size;
        if (reused.first_gabor_level < 2) continue;  // a small frame's scales start at level 0 or 1: nothing is dead
        EXPECT_FALSE(overlaps(reused, false).empty()) << size;  // the reuse happened
        EXPECT_LT(reused.total, kept.total) << size;
    }
}

// center_surround writes channel c of pair p at features[p] + c · feature_stride.
TEST(FrameLayout, APairsFeatureMapsAreFeatureStrideApart) {
    Config six_orientations;
    six_orientations.gabor.orientations = 6;
    for (const Config& config : {Config{}, six_orientations})
    for (const cv::Size size : sizes) {
        const FrameLayout l(config, size);
        const int pairs = static_cast<int>(l.pairs.size());
        ASSERT_EQ(l.features.size(), static_cast<std::size_t>(pairs * (5 + config.gabor.orientations)));
        EXPECT_GE(l.feature_stride, l.map_words(l.pairs.front().center)) << size;
        for (int k = 0; k < l.feature_count; ++k)
            EXPECT_EQ(l.features[k], l.features[k % pairs] + static_cast<uint64_t>(k / pairs) * l.feature_stride) << size << " map " << k;
    }
}

TEST(FrameLayout, Level0IsOnTheDeviceOnlyWhereACentreIsAtIt) {
    EXPECT_FALSE(FrameLayout(Config{}, {640, 480}).level0_on_device);
    Config config;
    config.feature_maps.centers = {0, 1, 2};
    const FrameLayout l(config, {640, 480});
    EXPECT_TRUE(l.level0_on_device);
    // Every level is read by the centre-surround pass: none is reused.
    EXPECT_EQ(overlaps(l, false), std::vector<std::string>{});
    EXPECT_EQ(l.total, FrameLayout(config, {640, 480}, PlaneReuse::none).total);
}

}  // namespace
}  // namespace saccade
