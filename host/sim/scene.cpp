// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#include "sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glm/geometric.hpp>
#include <opencv2/core/utility.hpp>

namespace saccade {

namespace {

constexpr double no_hit = std::numeric_limits<double>::infinity();

// Distance along the ray to the plane through `point` with normal `normal`, or no_hit.
double ray_plane(const glm::dvec3& from, const glm::dvec3& dir, const glm::dvec3& point, const glm::dvec3& normal) {
    const double facing = glm::dot(dir, normal);
    if (std::abs(facing) < 1e-12) return no_hit;
    const double t = glm::dot(point - from, normal) / facing;
    return t > 1e-6 ? t : no_hit;
}

cv::Vec3b room_colour(const Room& room, const glm::dvec3& p) {
    const double eps = 1e-6;
    if (p.z < eps) {  // floor: 1 m checker tiles
        const bool dark = (static_cast<int>(std::floor(p.x)) + static_cast<int>(std::floor(p.y))) % 2 != 0;
        return dark ? cv::Vec3b(95, 100, 105) : cv::Vec3b(140, 145, 150);
    }
    if (p.z > room.height - eps) return {215, 215, 215};      // ceiling
    if (p.y > room.width / 2 - eps) return {190, 80, 20};      // the blue wall
    if (p.y < -room.width / 2 + eps) return {150, 175, 190};   // beige
    if (p.x > room.length - eps) return {175, 175, 170};       // front: light grey
    return {120, 125, 125};                                    // back
}

double room_distance(const Room& room, const glm::dvec3& from, const glm::dvec3& dir) {
    double t = no_hit;
    const glm::dvec3 faces[6][2] = {{{0, 0, 0}, {0, 0, 1}},
                                    {{0, 0, room.height}, {0, 0, 1}},
                                    {{0, room.width / 2, 0}, {0, 1, 0}},
                                    {{0, -room.width / 2, 0}, {0, 1, 0}},
                                    {{room.length, 0, 0}, {1, 0, 0}},
                                    {{0, 0, 0}, {1, 0, 0}}};
    for (const auto& [point, normal] : faces) t = std::min(t, ray_plane(from, dir, point, normal));
    return t;
}

// Bilinear texture lookup at texel coordinates (x, y), the border replicated: smooth marker
// edges, so that ArUco's sub-pixel corners find where the geometry put them.
cv::Vec3b bilinear(const cv::Mat& texture, double x, double y) {
    x = std::clamp(x, 0.0, texture.cols - 1.0);
    y = std::clamp(y, 0.0, texture.rows - 1.0);
    const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
    const int x1 = std::min(x0 + 1, texture.cols - 1), y1 = std::min(y0 + 1, texture.rows - 1);
    const double fx = x - x0, fy = y - y0;
    cv::Vec3b out;
    for (int c = 0; c < 3; ++c) {
        const double top = (1 - fx) * texture.at<cv::Vec4b>(y0, x0)[c] + fx * texture.at<cv::Vec4b>(y0, x1)[c];
        const double bottom = (1 - fx) * texture.at<cv::Vec4b>(y1, x0)[c] + fx * texture.at<cv::Vec4b>(y1, x1)[c];
        out[c] = cv::saturate_cast<uchar>((1 - fy) * top + fy * bottom);
    }
    return out;
}

// The panel's colour where the ray meets it, if it meets an opaque part of it.
bool panel_hit(const Panel& panel, const glm::dvec3& from, const glm::dvec3& dir, double& t, cv::Vec3b& colour) {
    const double hit = ray_plane(from, dir, panel.origin, glm::cross(panel.u, panel.v));
    if (hit == no_hit) return false;
    const glm::dvec3 local = from + hit * dir - panel.origin;
    const double a = glm::dot(local, panel.u) / glm::dot(panel.u, panel.u);
    const double b = glm::dot(local, panel.v) / glm::dot(panel.v, panel.v);
    if (a < 0 || a >= 1 || b < 0 || b >= 1) return false;
    const cv::Mat& texture = panel.texture;
    if (texture.at<cv::Vec4b>(static_cast<int>(b * texture.rows), static_cast<int>(a * texture.cols))[3] == 0) return false;
    t = hit;
    colour = bilinear(texture, a * texture.cols - 0.5, b * texture.rows - 0.5);
    return true;
}

struct Hit {
    double t = no_hit;
    cv::Vec3b colour{0, 0, 0};
    std::optional<std::size_t> panel;  // none: a face of the room, or nothing
};

// What the ray from `from` along `dir` meets first: a face of the room or an opaque panel.
Hit nearest_hit(const Scene& scene, const glm::dvec3& from, const glm::dvec3& dir) {
    Hit hit;
    hit.t = room_distance(scene.room, from, dir);
    if (hit.t < no_hit) hit.colour = room_colour(scene.room, from + hit.t * dir);
    for (std::size_t i = 0; i < scene.panels.size(); ++i) {
        double t;
        cv::Vec3b c;
        if (panel_hit(scene.panels[i], from, dir, t, c) && t < hit.t) hit = {t, c, i};
    }
    return hit;
}

}  // namespace

Panel upright_panel(const glm::dvec3& centre, double yaw, double width, double height, cv::Mat texture) {
    const glm::dvec3 right(-std::sin(yaw), std::cos(yaw), 0.0);  // as seen by a viewer facing the panel
    const glm::dvec3 up(0, 0, 1);
    return {centre - 0.5 * width * right + 0.5 * height * up, width * right, -height * up, std::move(texture)};
}

void render(const Scene& scene, const CameraPose& pose, const PinholeCamera& camera, cv::Mat& image) {
    image.create(camera.size, CV_8UC3);
    cv::parallel_for_(cv::Range(0, camera.size.height), [&](const cv::Range& rows) {
        for (int v = rows.start; v < rows.end; ++v) {
            auto* out = image.ptr<cv::Vec3b>(v);
            for (int u = 0; u < camera.size.width; ++u) out[u] = nearest_hit(scene, pose.centre, direction_through(pose, camera, cv::Point2d(u, v))).colour;
        }
    });
}

std::optional<std::size_t> panel_at(const Scene& scene, const CameraPose& pose, const PinholeCamera& camera, cv::Point2d pixel) {
    return nearest_hit(scene, pose.centre, direction_through(pose, camera, pixel)).panel;
}

bool project(const CameraPose& pose, const PinholeCamera& camera, const glm::dvec3& world, cv::Point2d& pixel) {
    const glm::dvec3 c = pose.to_camera(world);
    if (c.z <= 0) return false;
    pixel = {camera.fx * c.x / c.z + camera.cx, camera.fy * c.y / c.z + camera.cy};
    return true;
}

}  // namespace saccade
