// Thrust allocation: axis effort (-1..1 of each axis's capacity) -> wrench -> one thrust per thruster.
#pragma once

#include <span>
#include <vector>

#include <Eigen/Core>

#include "dualeye/control.hpp"

namespace dualeye {

class Allocation {
 public:
  // Throws std::invalid_argument naming the thruster for a non-finite effect or a limit that is not > 0, and
  // when there is no thruster at all.
  explicit Allocation(const std::vector<ThrusterSpec>& thrusters);

  std::size_t thruster_count() const { return limits_forward_.size(); }

  // Capacity of an axis: the largest wrench along that axis alone the thrusters can produce (N, or N m for
  // yaw), per direction, since forward and reverse thrust limits differ. 0 for an axis the layout cannot
  // produce on its own (it would drag other axes along).
  const AxisValues& capacity_positive() const { return capacity_positive_; }
  const AxisValues& capacity_negative() const { return capacity_negative_; }

  // effort[axis] in -1..1 (clamped) times that direction's capacity.
  AxisValues wrench(const AxisValues& effort) const;

  // The inverse of wrench(): the effort the thrusts (N, one per thruster) produce, per axis, clamped to -1..1;
  // 0 on an axis without capacity.
  AxisValues effort_of(std::span<const double> thrusts_n) const;

  // Least-squares (minimum-norm) thrusts for the wrench, scaled down uniformly when any thruster would pass
  // its limit. thrusts_n.size() must equal thruster_count().
  void thrusts(const AxisValues& wrench, std::span<double> thrusts_n) const;

 private:
  Eigen::VectorXd solve(const Eigen::Vector4d& wrench) const;
  // The factor (<= any) that brings every thrust inside its limit; +inf for an all-zero vector.
  double fit_scale(const Eigen::VectorXd& thrusts) const;

  Eigen::Matrix<double, 4, Eigen::Dynamic> effect_;  // B: wrench = B * thrusts
  Eigen::Matrix<double, Eigen::Dynamic, 4> pinv_;
  std::vector<double> limits_forward_, limits_reverse_;
  AxisValues capacity_positive_{}, capacity_negative_{};
};

}  // namespace dualeye
