#include "tracker.hpp"

#include <limits>

#include "saccade/error.hpp"

namespace saccade {

double Tracker::observe(const Eigen::VectorXd& z) {
    if (!filter_) {
        filter_.emplace(z, config_);
        return std::numeric_limits<double>::infinity();
    }
    filter_->predict();
    const Gaussian predicted = filter_->belief();
    filter_->update(z);
    return kl_divergence_bits(filter_->belief(), predicted);
}

void Tracker::coast() {
    if (filter_) filter_->predict();
}

const Gaussian& Tracker::belief() const {
    if (!filter_) throw Error("tracker: no belief before the first detection");
    return filter_->belief();
}

}  // namespace saccade
