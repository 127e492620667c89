#include "engine/filter/pose_filter.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dualeye {

double alpha_beta_noise_ratio(double alpha, double beta) {
  return std::sqrt((2 * alpha * alpha + 2 * beta - 3 * alpha * beta) / (alpha * (4 - 2 * alpha - beta)));
}

Transform PoseFilter::update(const Transform& measured, bool detected, double dt_s) {
  if (!(dt_s > 0)) throw std::invalid_argument("PoseFilter::update: dt_s must be > 0");
  const Eigen::Vector3d predicted = state_.translation_mm + velocity_mm_s_ * dt_s;
  const Eigen::Vector3d innovation = measured.translation_mm - predicted;
  const bool jump = !primed_ || innovation.norm() > params_.gate_mm ||
                    rotation_angle_deg(measured.rotation, state_.rotation) > params_.gate_deg;
  if (!detected || jump) {
    primed_ = detected;
    state_ = measured;
    velocity_mm_s_.setZero();
    return measured;
  }
  state_.translation_mm = predicted + params_.alpha * innovation;
  velocity_mm_s_ += params_.beta / dt_s * innovation;
  state_.rotation = canonical(state_.rotation.slerp(params_.rotation_alpha, measured.rotation));
  return state_;
}

}  // namespace dualeye
