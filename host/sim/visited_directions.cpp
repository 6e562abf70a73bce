// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/visited_directions.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include <glm/geometric.hpp>

#include "saccade/error.hpp"
#include "sim/scene.hpp"

namespace saccade {

VisitedDirections::VisitedDirections(int size, int memory, VisitMaps resets) : size_(size), memory_(memory), resets_(resets) {
    if (size < 1) throw Error("VisitedDirections: size >= 1 expected, got " + std::to_string(size));
    if (memory < 1) throw Error("VisitedDirections: memory >= 1 fixation expected, got " + std::to_string(memory));
}

void VisitedDirections::visit(const glm::dvec3& direction) {
    ++fixations_;
    visits_.push_back({glm::normalize(direction), fixations_});
    std::erase_if(visits_, [&](const Visit& v) { return fixations_ - v.fixation >= memory_; });
}

std::pair<cv::Mat, cv::Mat> VisitedDirections::maps(const CameraPose& pose, const PinholeCamera& camera) const {
    cv::Mat T(size_, size_, CV_32F, cv::Scalar(1)), E(size_, size_, CV_32F, cv::Scalar(1));
    const double cell_w = static_cast<double>(camera.size.width) / size_, cell_h = static_cast<double>(camera.size.height) / size_;
    const double radius = 0.5 * std::hypot(cell_w, cell_h);
    std::vector<long> latest(static_cast<std::size_t>(size_) * size_, 0);
    for (const Visit& v : visits_) {
        cv::Point2d pixel;
        if (!project(pose, camera, pose.centre + v.direction, pixel)) continue;  // behind the camera
        const double u = pixel.x, w = pixel.y;
        for (int y = 0; y < size_; ++y)
            for (int x = 0; x < size_; ++x) {
                // The distance from the visit's pixel to the region's rectangle (0 inside it).
                const double dx = std::max({x * cell_w - u, 0.0, u - (x + 1) * cell_w});
                const double dy = std::max({y * cell_h - w, 0.0, w - (y + 1) * cell_h});
                long& region = latest[static_cast<std::size_t>(y) * size_ + x];
                if (std::hypot(dx, dy) < radius) region = std::max(region, v.fixation);
            }
    }
    for (int r = 0; r < size_ * size_; ++r) std::tie(T.at<float>(r / size_, r % size_), E.at<float>(r / size_, r % size_)) = maps_of(latest[r]);
    return {T, E};
}

std::pair<float, float> VisitedDirections::at(const std::function<bool(const glm::dvec3&)>& near) const {
    long latest = 0;
    for (const Visit& v : visits_)
        if (near(v.direction)) latest = std::max(latest, v.fixation);
    return maps_of(latest);
}

std::pair<float, float> VisitedDirections::maps_of(long latest) const {
    if (latest == 0) return {1.0f, 1.0f};
    return {resets_.T ? 0.0f : 1.0f, resets_.E ? static_cast<float>(fixations_ - latest) / static_cast<float>(memory_) : 1.0f};
}

}  // namespace saccade
