// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/detection_rows.hpp"

#include <algorithm>
#include <memory>

#include "bench/command/cascades.hpp"
#include "bench/command/stopwatch.hpp"
#include "saccade/attention/cascade_detector.hpp"
#include "saccade/attention/foa.hpp"
#include "saccade/attention/host_config.hpp"

namespace saccade::cli {

namespace {

// Times and found-flags of one kind of search over the timed frames.
struct Search {
    std::vector<double> ms;
    std::vector<bool> found;
    void add(double elapsed, bool any) {
        ms.push_back(elapsed);
        found.push_back(any);
    }
    TimingRow row(std::string task, const std::string& size) const {
        TimingRow r = summarise(std::move(task), "cpu", size, ms);
        r.found_share = static_cast<double>(std::ranges::count(found, true)) / static_cast<double>(found.size());
        return r;
    }
    // A search in the FOA, beside the whole image's `whole` for the same targets.
    TimingRow row(std::string task, const std::string& size, const Search& whole) const {
        TimingRow r = row(std::move(task), size);
        int both = 0;
        for (std::size_t i = 0; i < found.size(); ++i) both += found[i] && whole.found[i] ? 1 : 0;
        if (const auto whole_found = std::ranges::count(whole.found, true); whole_found > 0)
            r.found_where_whole_found = static_cast<double>(both) / static_cast<double>(whole_found);
        return r;
    }
};

// The FOA a tracked target would give: the top-down window around the box the whole-image
// search found, else (nothing found) the same window around a centred box a quarter of the frame.
cv::Rect foa_for(const std::vector<Detection>& whole, cv::Size size) {
    const cv::Rect target = whole.empty() ? cv::Rect(size.width * 3 / 8, size.height * 3 / 8, size.width / 4, size.height / 4)
                                          : whole.front().box;
    return top_down_foa(target, size, FoaConfig{});
}

// Searches for `count` targets (the first `count` detectors) in `region`; true when any is found.
bool search(std::vector<std::unique_ptr<CascadeDetector>>& detectors, std::size_t count, const cv::Mat& frame,
            cv::Rect region) {
    bool any = false;
    for (std::size_t i = 0; i < count; ++i) any = !detectors[i]->detect(frame, region).empty() || any;
    return any;
}

}  // namespace

std::vector<TimingRow> detection_rows(const std::vector<cv::Mat>& frames, int warmup, const std::string& size) {
    std::vector<std::unique_ptr<CascadeDetector>> detectors;
    for (std::size_t i = 0; i < bench_cascade_names.size(); ++i)
        detectors.push_back(std::make_unique<CascadeDetector>(CascadeDetectorConfig{.cascade = bench_cascade(i)}));
    const cv::Rect whole_image(0, 0, frames.front().cols, frames.front().rows);
    Search one_foa, one_whole, three_foa, three_whole;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const cv::Mat& frame = frames[i];
        std::vector<Detection> whole;
        const double whole_ms = time_ms([&] { whole = detectors[0]->detect(frame, whole_image); });
        const cv::Rect foa = foa_for(whole, frame.size());
        bool found_foa = false, found_three_foa = false, found_three_whole = false;
        const double foa_ms = time_ms([&] { found_foa = search(detectors, 1, frame, foa); });
        const double three_foa_ms = time_ms([&] { found_three_foa = search(detectors, 3, frame, foa); });
        const double three_whole_ms = time_ms([&] { found_three_whole = search(detectors, 3, frame, whole_image); });
        if (static_cast<int>(i) < warmup) continue;
        one_whole.add(whole_ms, !whole.empty());
        one_foa.add(foa_ms, found_foa);
        three_foa.add(three_foa_ms, found_three_foa);
        three_whole.add(three_whole_ms, found_three_whole);
    }
    return {one_foa.row("search 1 target in FOA", size, one_whole), one_whole.row("search 1 target in whole image", size),
            three_foa.row("search 3 targets in FOA", size, three_whole), three_whole.row("search 3 targets in whole image", size)};
}

}  // namespace saccade::cli
