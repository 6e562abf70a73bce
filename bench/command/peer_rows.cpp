// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "bench/command/peer_rows.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/saliency.hpp>

#include "bench/command/stopwatch.hpp"

namespace saccade::cli {

namespace {

std::vector<double> time_static(cv::saliency::StaticSaliency& peer, const std::vector<cv::Mat>& frames, int warmup) {
    cv::Mat map;
    return time_frames(frames, warmup, [&](const cv::Mat& frame) { peer.computeSaliency(frame, map); });
}

std::vector<double> time_bin_wang(const std::vector<cv::Mat>& frames, int warmup) {
    auto peer = cv::saliency::MotionSaliencyBinWangApr2014::create();
    peer->setImagesize(frames.front().cols, frames.front().rows);
    peer->init();
    cv::Mat grey, map;
    return time_frames(frames, warmup, [&](const cv::Mat& frame) {
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
        peer->computeSaliency(grey, map);
    });
}

const TimingRow* find_maps_row(const std::vector<TimingRow>& rows, const std::string& backend, const std::string& size) {
    for (const TimingRow& r : rows)
        if (r.task == "maps" && r.backend == backend && r.size == size) return &r;
    return nullptr;
}

}  // namespace

std::vector<TimingRow> peer_rows(const std::vector<cv::Mat>& frames, int warmup, const std::string& size) {
    auto residual = cv::saliency::StaticSaliencySpectralResidual::create();
    auto fine_grained = cv::saliency::StaticSaliencyFineGrained::create();
    return {summarise("opencv spectral residual", "opencv", size, time_static(*residual, frames, warmup)),
            summarise("opencv fine-grained", "opencv", size, time_static(*fine_grained, frames, warmup)),
            summarise("opencv BinWang motion", "opencv", size, time_bin_wang(frames, warmup))};
}

void add_ratios(std::vector<TimingRow>& peers, const std::vector<TimingRow>& saccade_rows) {
    for (TimingRow& peer : peers) {
        if (const TimingRow* cpu = find_maps_row(saccade_rows, "cpu", peer.size)) peer.ratio_to_cpu = peer.median_ms / cpu->median_ms;
        if (const TimingRow* vk = find_maps_row(saccade_rows, "vulkan", peer.size)) peer.ratio_to_vulkan = peer.median_ms / vk->median_ms;
    }
}

}  // namespace saccade::cli
