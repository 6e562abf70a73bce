// SPDX-FileCopyrightText: 2026 The saccade authors
// SPDX-License-Identifier: Apache-2.0
#pragma once
#include <string>

namespace saccade {

// The host's configuration, one plain struct tree like saccade::Config; the keys in error
// messages are the field paths (`tracking.image.measurement_sigma`, `switching.L`, `foa.fraction`).
// The main paper gives only the uncertainty threshold; every other default is our choice and
// says why.

// The noises of a Kalman filter over the target position (see kalman_filter.hpp), in the units
// of the measurement and per frame.
struct KalmanConfig {
    // σ_a of the white acceleration that the constant-velocity model leaves unexplained, per
    // frame². It sets a floor under the uncertainty of a still target: every view then still
    // tells what the noise hid, about ½·log2(1 + P⁻/σ_m²) bit per axis, and only the ratio
    // σ_a/σ_m decides it. At σ_m = 2 px the mean over a settled track was 0.05 bit at σ_a = 0,
    // 0.08 at 0.001, 0.15 at 0.005 and 0.22 at 0.01 (x, y, scale): above about 0.003 the mean
    // exceeds the paper's 0.12 bit. In the searching mode the robot stands and the target is
    // still in the image.
    float acceleration_sigma = 0.001f;
    // σ_m of one detection on each axis, where the detector gives no covariance of its own: a
    // few pixels for a box found by a detector.
    float measurement_sigma = 2.0f;
    // The prior of a track, before its first detection: the position within σ_p0 of where the
    // detector found it, the velocity within σ_v0 of 0 (the target moves less than this many
    // units a frame). With σ_v0 > σ_p0 the first detection informs less than the second, which
    // also tells the velocity: the uncertainty rises and then falls, as in the paper's Fig. 8.
    float initial_position_sigma = 4.0f;
    float initial_velocity_sigma = 10.0f;
};

struct TrackingConfig {
    // x, y and scale (√(width·height)) of a detection's box, in pixels.
    KalmanConfig image;
    // The 3-D position in metres, where the detector gives depth: in the task frame where the
    // camera's pose is known (the robot's motion is then no motion of the target), else in the
    // camera frame. The detector's own covariance (ArUco's from its corner noise, growing with
    // the distance) is used where it gives one, σ_m otherwise. σ_p0: a sign is known within
    // 10 cm once found; σ_v0: it moves less than 5 cm a frame (half a metre a second at 10
    // frames/s). σ_a: see the comment above and docs/host.md for what it does to t1.
    KalmanConfig space{.acceleration_sigma = 5e-6f,
                       .measurement_sigma = 0.01f,
                       .initial_position_sigma = 0.1f,
                       .initial_velocity_sigma = 0.3f};
    // σ of the camera's orientation in the task frame, radians (the head's encoders and its
    // vibration): it moves a 3-D measurement mapped by the pose by σ·distance across the line of
    // sight. The simulated head jitters by 1 mrad (ExperimentConfig::head_jitter).
    float orientation_sigma = 1e-3f;
    // σ of the camera's position in the task frame, metres, on each axis (the robot's
    // localisation): it bounds how well a target's task position can be known however near the
    // camera comes. The simulated robot is localised to 1 cm (ExperimentConfig::localisation_noise).
    float position_sigma = 0.01f;
};

// The transitions of the paper's Fig. 2 (see state_machine.hpp).
struct SwitchingConfig {
    // L: frames a lost target is still looked for at its last region (tt) before bottom-up
    // search resumes (tb). Not given in the paper: a third of a second at 30 frames/s.
    int L = 10;
    // Observation uncertainty (bits) below which the target is known well enough to operate (t1);
    // the paper's value.
    float uncertainty_threshold = 0.12f;
};

// The map FOAs are chosen from in the bottom-up states: local surprise LS (the main paper's
// choice: onsets, offsets and motion of salient objects stand out) or the saliency map S.
enum class AttentionMap { surprise, saliency };

// FOA selection from an attention map (see foa.hpp).
struct FoaConfig {
    AttentionMap map = AttentionMap::surprise;
    // With map = surprise: below this peak of LS, in bits, nothing changed in view and the FOA
    // comes from S. With the default accumulated beliefs a still scene's LS falls under a
    // thousandth of its first value within 60 frames, and an object that leaves stands out
    // (the tests Surprise.AccumulatedBeliefs… and Pipeline.SurpriseIsHighestWhere…).
    float surprise_floor = 0.01f;
    // A region is the connected area around a maximum above this fraction of its value.
    float fraction = 0.5f;
    // Added on each side of the region's or the target's box, as a fraction of its side: a
    // detector needs context around the salient blob (an ArUco marker its white quiet zone),
    // and a moving target room to stay in the top-down window.
    float margin = 0.25f;
    // Bounds of the FOA's side in input pixels: below min_side a cascade detector has no room for
    // its window, above max_side a bottom-up FOA no longer saves work over the whole image (a
    // top-down FOA is as large as its target needs).
    int min_side = 32;
    int max_side = 320;
    // Share of the inhibition of return that survives each frame while the view is still:
    // 1 inhibits an attended region until the camera moves, 0 only for the next selection.
    float ior_decay = 0.9f;
};

struct HostConfig {
    TrackingConfig tracking;
    SwitchingConfig switching;
    FoaConfig foa;
};

// Checks every value; throws saccade::Error naming `where`, the key and its allowed range.
void validate(const HostConfig& config, const std::string& where = "host config");

}  // namespace saccade
