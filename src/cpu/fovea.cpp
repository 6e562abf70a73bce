// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "cpu/fovea_passes.hpp"

#include "saccade/fovea.hpp"

namespace saccade::cpu {

void fovea(const cv::Mat& bgr, const std::vector<cv::Rect>& windows, int size, cv::Mat& F) {
    const int levels = static_cast<int>(windows.size());
    F.create(levels * size, size, CV_32F);
    for (int k = 0; k < levels; ++k) {
        for (int j = 0; j < size; ++j)
            for (int i = 0; i < size; ++i) {
                const cv::Rect cell = cell_rect(windows[k], size, {i, j});
                unsigned sum = 0;
                for (int y = cell.y; y < cell.y + cell.height; ++y) {
                    const uchar* row = bgr.ptr<uchar>(y);
                    for (int x = 3 * cell.x; x < 3 * (cell.x + cell.width); ++x) sum += row[x];
                }
                const auto count = static_cast<unsigned>(cell.area());
                F.at<float>(k * size + j, i) = static_cast<float>(sum) / static_cast<float>(3u * 255u * count);
            }
    }
}

}  // namespace saccade::cpu
