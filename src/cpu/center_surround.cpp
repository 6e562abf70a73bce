#include "cpu/passes.hpp"

namespace saccade::cpu {

void center_surround(const cv::Mat& center, const cv::Mat& surround, int levels_up, cv::Mat& out, cv::Mat& scratch) {
    interpolate_level(surround, levels_up, center.size(), scratch);
    cv::absdiff(center, scratch, out);
}

}  // namespace saccade::cpu
