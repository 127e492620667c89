#include "host/led/velocity_filter.hpp"

#include <cmath>

namespace dualeye::led {

Eigen::Vector3d VelocityFilter::update(double time_s, const Eigen::Vector3d& position) {
  if (last_ && time_s > last_->time_s) {
    const double dt = time_s - last_->time_s;
    const Eigen::Vector3d derivative = (position - last_->position) / dt;
    const double gain = tau_s_ > 0 ? 1 - std::exp(-dt / tau_s_) : 1;
    velocity_ += gain * (derivative - velocity_);
  }
  if (!last_ || time_s > last_->time_s) last_ = Sample{time_s, position};
  return velocity_;
}

}  // namespace dualeye::led
