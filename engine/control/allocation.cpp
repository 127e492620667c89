#include "engine/control/allocation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/QR>

namespace dualeye {
namespace {

void check_spec(const ThrusterSpec& spec) {
  const std::string who = "thruster '" + spec.name + "': ";
  for (double e : spec.effect)
    if (!std::isfinite(e)) throw std::invalid_argument(who + "effect must be finite");
  if (!std::isfinite(spec.max_thrust_n) || spec.max_thrust_n <= 0)
    throw std::invalid_argument(who + "max_thrust_n must be > 0");
  if (!std::isfinite(spec.max_reverse_thrust_n) || spec.max_reverse_thrust_n <= 0)
    throw std::invalid_argument(who + "max_reverse_thrust_n must be > 0");
}

}  // namespace

Allocation::Allocation(const std::vector<ThrusterSpec>& thrusters) {
  if (thrusters.empty()) throw std::invalid_argument("thrusters: at least one is needed");
  const auto n = static_cast<Eigen::Index>(thrusters.size());
  effect_.resize(4, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const ThrusterSpec& spec = thrusters[static_cast<std::size_t>(i)];
    check_spec(spec);
    for (int axis = 0; axis < kAxes; ++axis) effect_(axis, i) = spec.effect[axis];
    limits_forward_.push_back(spec.max_thrust_n);
    limits_reverse_.push_back(spec.max_reverse_thrust_n);
  }
  // Precomputed once: the layout never changes while the controller lives.
  pinv_ = Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd>(effect_).pseudoInverse();

  for (int axis = 0; axis < kAxes; ++axis) {
    const Eigen::Vector4d unit = Eigen::Vector4d::Unit(axis);
    const Eigen::VectorXd t = solve(unit);
    // Least squares answers something even for an axis the layout cannot push alone; that is no capacity.
    if ((effect_ * t - unit).norm() > 1e-9) continue;
    const double pos = fit_scale(t), neg = fit_scale(-t);
    capacity_positive_[axis] = std::isfinite(pos) ? pos : 0.0;
    capacity_negative_[axis] = std::isfinite(neg) ? neg : 0.0;
  }
}

Eigen::VectorXd Allocation::solve(const Eigen::Vector4d& wrench) const { return pinv_ * wrench; }

double Allocation::fit_scale(const Eigen::VectorXd& thrusts) const {
  double scale = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < thrusts.size(); ++i) {
    const double t = thrusts(i);
    if (t == 0) continue;
    const auto k = static_cast<std::size_t>(i);
    scale = std::min(scale, (t > 0 ? limits_forward_[k] : limits_reverse_[k]) / std::abs(t));
  }
  return scale;
}

AxisValues Allocation::wrench(const AxisValues& effort) const {
  AxisValues w{};
  for (int axis = 0; axis < kAxes; ++axis) {
    const double e = std::clamp(effort[axis], -1.0, 1.0);
    w[axis] = e * (e >= 0 ? capacity_positive_[axis] : capacity_negative_[axis]);
  }
  return w;
}

AxisValues Allocation::effort_of(std::span<const double> thrusts_n) const {
  if (thrusts_n.size() != thruster_count())
    throw std::invalid_argument("Allocation::effort_of: " + std::to_string(thrusts_n.size()) + " thrusts for " +
                                std::to_string(thruster_count()) + " thrusters");
  const Eigen::Vector4d w = effect_ * Eigen::Map<const Eigen::VectorXd>(thrusts_n.data(), thrusts_n.size());
  AxisValues effort{};
  for (int axis = 0; axis < kAxes; ++axis) {
    const double capacity = w[axis] >= 0 ? capacity_positive_[axis] : capacity_negative_[axis];
    effort[axis] = capacity > 0 ? std::clamp(w[axis] / capacity, -1.0, 1.0) : 0.0;
  }
  return effort;
}

void Allocation::thrusts(const AxisValues& wrench, std::span<double> thrusts_n) const {
  if (thrusts_n.size() != thruster_count())
    throw std::invalid_argument("Allocation::thrusts: wrong thruster count");
  Eigen::VectorXd t = solve(Eigen::Vector4d(wrench[0], wrench[1], wrench[2], wrench[3]));
  // One factor for all thrusters keeps the wrench's direction: clipping only the saturated thruster of the yaw
  // pair would leave its partner's extra thrust as a yaw moment nobody asked for, and the vehicle would turn.
  const double scale = fit_scale(t);
  if (scale < 1) t *= scale;
  for (std::size_t i = 0; i < thrusts_n.size(); ++i) thrusts_n[i] = t(static_cast<Eigen::Index>(i));
}

}  // namespace dualeye
