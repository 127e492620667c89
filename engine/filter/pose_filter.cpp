#include "engine/filter/pose_filter.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dualeye {
namespace {

void check_range(const char* name, double value, double lo, double hi, bool lo_open) {
  const bool ok = (lo_open ? value > lo : value >= lo) && value <= hi;
  if (!ok) throw std::invalid_argument(std::string("filter.") + name + " out of range: " + std::to_string(value));
}

}  // namespace

double alpha_beta_noise_ratio(double alpha, double beta) {
  return std::sqrt((2 * alpha * alpha + 2 * beta - 3 * alpha * beta) / (alpha * (4 - 2 * alpha - beta)));
}

PoseFilter::PoseFilter(const PoseFilterParams& params) : params_(params) {
  check_range("alpha", params.alpha, 0, 1, true);
  check_range("beta", params.beta, 0, std::min(2.0, 4 - 2 * params.alpha) - 1e-12, false);
  check_range("rotation_alpha", params.rotation_alpha, 0, 1, true);
  check_range("gate_mm", params.gate_mm, 0, INFINITY, true);
  check_range("gate_deg", params.gate_deg, 0, INFINITY, true);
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
