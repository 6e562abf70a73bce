// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "sim/scene.hpp"

namespace saccade {

struct Sign {
    int marker_id;
    glm::dvec3 centre;  // world, metres
    double yaw;         // the way it faces
};

struct WorldConfig {
    unsigned seed = 1;                       // places the bright spots; the same seed, the same world
    std::string dictionary = "DICT_4X4_50";
    double sign_side = 0.8;                  // metres
    double marker_fraction = 0.4;            // the marker's side over the sign's (at most 0.5)
    double person_speed = 0.6;               // m/s, walking back and forth across the room
};

// The experiments' world: three signs of the same red with different markers at different
// distances and bearings, bright spots on the front wall, the blue wall, and a person walking
// across the room.
class SimulatedWorld {
public:
    explicit SimulatedWorld(const WorldConfig& config = {});
    const std::vector<Sign>& signs() const { return signs_; }
    double marker_length() const { return config_.sign_side * config_.marker_fraction; }
    const std::string& dictionary() const { return config_.dictionary; }  // of the signs' markers
    glm::dvec3 person_position(double time) const;
    // From `start_time` on, the person walks from `from` to `via`, stands there for `pause`
    // seconds, walks on to `to` at person_speed and stays there, instead of walking back and
    // forth across the room: an occlusion scripted by an experiment.
    void walk_person(const glm::dvec3& from, const glm::dvec3& via, const glm::dvec3& to, double start_time, double pause);
    const Scene& scene_at(double time);  // the person moved to where it is at `time` (seconds)
    // What a panel of the scene is: "sign N" (its marker id), "spot" or "person".
    std::string panel_name(std::size_t panel) const;

private:
    WorldConfig config_;
    std::vector<Sign> signs_;
    Scene scene_;
    std::size_t person_panel_ = 0;
    struct Walk {
        glm::dvec3 from, via, to;
        double start_time, pause;
    };
    std::optional<Walk> walk_;
};

}  // namespace saccade
