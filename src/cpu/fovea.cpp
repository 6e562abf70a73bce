#include "cpu/fovea_passes.hpp"

#include "saccade/fovea.hpp"

namespace saccade::cpu {

void fovea(const cv::Mat& bgr, const std::vector<cv::Rect>& windows, int size, cv::Mat& F) {
    const int levels = static_cast<int>(windows.size());
    F.create(levels * size, size, CV_32F);
    for (int k = 0; k < levels; ++k) {
        const cv::Rect& w = windows[k];
        for (int j = 0; j < size; ++j) {
            const int y0 = cell_start(w.y, w.height, size, j), y1 = cell_start(w.y, w.height, size, j + 1);
            for (int i = 0; i < size; ++i) {
                const int x0 = cell_start(w.x, w.width, size, i), x1 = cell_start(w.x, w.width, size, i + 1);
                unsigned sum = 0;
                for (int y = y0; y < y1; ++y) {
                    const uchar* row = bgr.ptr<uchar>(y);
                    for (int x = 3 * x0; x < 3 * x1; ++x) sum += row[x];
                }
                const auto count = static_cast<unsigned>((x1 - x0) * (y1 - y0));
                F.at<float>(k * size + j, i) = static_cast<float>(sum) / static_cast<float>(3u * 255u * count);
            }
        }
    }
}

}  // namespace saccade::cpu
