#pragma once
#include <optional>

#include <Eigen/Core>

#include "host_config.hpp"
#include "kalman_filter.hpp"

namespace saccade {

// The track of the current target and its observation uncertainty (Sec. III-C of the main
// paper): each frame with a detection, the belief predicted from the last frame (the prior) is
// updated with the measurement (the posterior), and the uncertainty is KL(posterior ‖ prior)
// in bits. Repeated views of a target that behaves as the model expects change the belief
// less and less, so the uncertainty falls; a surprise (a jump) raises it.
class Tracker {
public:
    explicit Tracker(const KalmanConfig& config) : config_(config) {}

    // A detection z this frame. The first one starts the track and returns +∞: against no
    // prior knowledge (a flat prior) any observation is infinitely informative. Later ones
    // return KL(updated ‖ predicted) in bits.
    double observe(const Eigen::VectorXd& z);
    // A frame without a detection: the belief follows the model and grows less certain.
    // No uncertainty is defined for it. Does nothing before the first detection.
    void coast();
    // A new target: the next detection starts a new track.
    void reset() { filter_.reset(); }

    bool tracking() const { return filter_.has_value(); }
    // The belief over [position; velocity]; only while tracking().
    const Gaussian& belief() const;

private:
    KalmanConfig config_;
    std::optional<KalmanFilter> filter_;
};

}  // namespace saccade
