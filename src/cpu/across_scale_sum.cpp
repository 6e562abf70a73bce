#include "cpu/passes.hpp"

namespace saccade::cpu {

void across_scale_sum(const std::vector<LevelMap>& maps, int map_level, cv::Size size, cv::Mat& sum, cv::Mat& scratch) {
    sum.create(size, CV_32F);
    sum.setTo(0);
    for (const auto& [map, level] : maps) {
        if (level == map_level) {
            sum += *map;
            continue;
        }
        interpolate_level(*map, level - map_level, size, scratch);
        sum += scratch;
    }
}

}  // namespace saccade::cpu
