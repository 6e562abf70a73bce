// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <optional>
#include <vector>

#include <glm/vec3.hpp>
#include <opencv2/core.hpp>

#include "saccade/attention/pinhole_camera.hpp"
#include "sim/robot.hpp"

namespace saccade {

// A flat textured rectangle: texture pixel (0, 0) at `origin`, its columns along `u`, its rows
// along `v` (both full-length edge vectors). BGRA texture; alpha 0 is see-through.
struct Panel {
    glm::dvec3 origin, u, v;
    cv::Mat texture;  // CV_8UC4
    glm::dvec3 centre() const { return origin + 0.5 * (u + v); }
};

// An upright panel of `width` × `height` metres centred at `centre`, facing the direction `yaw`
// (its normal, from +X towards +Y), seen unmirrored from the front.
Panel upright_panel(const glm::dvec3& centre, double yaw, double width, double height, cv::Mat texture);

// A closed box room, X ∈ [0, length], Y ∈ [−width/2, width/2], Z ∈ [0, height], with a checker
// floor, one blue wall (the left, +Y), and panels standing in it.
struct Room {
    double length = 12, width = 10, height = 3;
};

struct Scene {
    Room room;
    std::vector<Panel> panels;
};

// Renders the scene as the camera sees it, by casting one ray a pixel: the nearest of the room's
// six faces and the panels. Deterministic; `image` is reused (CV_8UC3, camera.size).
void render(const Scene& scene, const CameraPose& pose, const PinholeCamera& camera, cv::Mat& image);

// The panel (its index in scene.panels) that the ray through an image point meets first; none
// where it meets a face of the room first.
std::optional<std::size_t> panel_at(const Scene& scene, const CameraPose& pose, const PinholeCamera& camera, cv::Point2d pixel);

// Where a world point falls in the image (pixels), and whether it is in front of the camera.
bool project(const CameraPose& pose, const PinholeCamera& camera, const glm::dvec3& world, cv::Point2d& pixel);

}  // namespace saccade
