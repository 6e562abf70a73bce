#include <opencv2/imgproc.hpp>

#include "cpu/passes.hpp"

namespace saccade::cpu {

// floor, not OpenCV's default ceil: 640×480 → … → 2×1 at level 8, as Itti et al.'s dyadic pyramid.
cv::Size pyr_down_size(cv::Size size) { return {size.width / 2, size.height / 2}; }

void pyr_down(const cv::Mat& src, cv::Mat& dst) {
    // cv::pyrDown is exactly the [1 4 6 4 1]/16 separable kernel with reflect-101 borders.
    cv::pyrDown(src, dst, pyr_down_size(src.size()), cv::BORDER_REFLECT_101);
}

}  // namespace saccade::cpu
