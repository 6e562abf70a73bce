// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/learning/sign_views.hpp"

#include <cmath>
#include <random>

#include <opencv2/imgproc.hpp>

#include "sim/robot.hpp"
#include "sim/scene.hpp"

namespace saccade {

namespace {

// The box of a sign's square in the image; empty when a corner is behind the camera or the box
// is not wholly in the image (a sign cut by the border does not count as seen).
cv::Rect sign_box(const Sign& sign, double side, const CameraPose& pose, const PinholeCamera& camera) {
    const glm::dvec3 right(-std::sin(sign.yaw), std::cos(sign.yaw), 0.0), up(0, 0, 1);
    std::vector<cv::Point2f> corners;
    for (const double a : {-0.5, 0.5})
        for (const double b : {-0.5, 0.5}) {
            cv::Point2d pixel;
            if (!project(pose, camera, sign.centre + a * side * right + b * side * up, pixel)) return {};
            corners.emplace_back(pixel);
        }
    const cv::Rect box = cv::boundingRect(corners);
    return (box & cv::Rect({0, 0}, camera.size)) == box ? box : cv::Rect();
}

}  // namespace

SignViews::SignViews(unsigned seed, const PinholeCamera& camera)
    : seed_(seed), camera_(camera), config_{.seed = seed}, world_(config_) {}

SignView SignViews::view(unsigned index) {
    std::mt19937 random(seed_ * 7919u + index);
    std::uniform_real_distribution<double> x(1.0, 3.5), y(-1.5, 1.5), offset(-0.35, 0.35), time(0.2, 20.0);
    std::uniform_int_distribution<std::size_t> which(0, world_.signs().size() - 1);
    SignView view;
    while (view.signs.empty()) {
        RobotState robot{.x = x(random), .y = y(random)};
        const Sign& aim = world_.signs()[which(random)];
        robot.heading = std::atan2(aim.centre.y - robot.y, aim.centre.x - robot.x) + offset(random);
        const CameraPose pose = robot.camera();
        for (const Sign& sign : world_.signs())
            if (const cv::Rect box = sign_box(sign, config_.sign_side, pose, camera_); !box.empty()) view.signs.push_back(box);
        if (view.signs.empty()) continue;
        const double t = time(random);
        render(world_.scene_at(t - 0.2), pose, camera_, view.previous);
        render(world_.scene_at(t), pose, camera_, view.frame);
    }
    return view;
}

}  // namespace saccade
