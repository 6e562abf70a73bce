// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include <opencv2/imgproc.hpp>

#include "cpu/contrast_row.hpp"
#include "cpu/passes.hpp"
#include "saccade/error.hpp"

namespace saccade::cpu {

void center_surround(const cv::Mat& center, const cv::Mat& surround, int levels_up, cv::Size size, cv::Mat& difference,
                     cv::Mat& scratch) {
    interpolate_level(surround, levels_up, size, scratch);
    cv::subtract(center(cv::Rect({0, 0}, size)), scratch, difference);
}

void contrast(const cv::Mat& difference, int channel, Contrast contrast, cv::Mat& feature) {
    const int channels = difference.channels();
    CV_Assert(difference.depth() == CV_32F && (channels == 1 || channels == 3) && channel >= 0 && channel < channels);
    feature.create(difference.size(), CV_32F);
    for (int y = 0; y < difference.rows; ++y)
        contrast_row(difference.ptr<float>(y), channels, channel, contrast, feature.ptr<float>(y), difference.cols);
}

void to_map_level(const cv::Mat& map, int level, int map_level, const std::vector<cv::Size>& map_sizes, cv::Mat& out,
                  cv::Mat& scratch) {
    if (level > map_level) return interpolate_level(map, level - map_level, map_sizes[map_level], out);
    if (level == map_level) return map.copyTo(out);
    // Level by level, each the [1 4 6 4 1] low-pass and decimation of pyr_down, alternating
    // between the two buffers so that the last step lands in `out`.
    const cv::Mat* from = &map;
    for (int l = level + 1; l <= map_level; ++l) {
        cv::Mat& to = (map_level - l) % 2 == 0 ? out : scratch;
        pyr_down(*from, map_sizes[l], to);
        from = &to;
    }
}

}  // namespace saccade::cpu
