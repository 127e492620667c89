// A temporal filter on the tracker's pose: a constant-velocity alpha-beta filter on translation and a slerp
// low-pass on rotation, with a gate that restarts it on a jump (re-acquisition after a false peak or a loss).
// The tracker runs it when filter.enabled is set (include/dualeye/config.hpp has the parameters).
#pragma once

#include "dualeye/config.hpp"
#include "dualeye/pose.hpp"

namespace dualeye {

// Steady-state ratio of filtered to measured position standard deviation for white measurement noise
// (the alpha-beta filter's variance reduction, sqrt((2a^2 + 2b - 3ab) / (a (4 - 2a - b)))).
double alpha_beta_noise_ratio(double alpha, double beta);

class PoseFilter {
 public:
  // params as validate(TrackerConfig) accepts them.
  explicit PoseFilter(const FilterParams& params) : params_(params) {}
  // One frame `dt_s` (> 0) after the last. Undetected frames restart the filter and pass the pose through, so
  // a lost marker is never extrapolated. Poses: T_cam_marker, mm.
  Transform update(const Transform& measured, bool detected, double dt_s);
  void reset() { primed_ = false; }

 private:
  FilterParams params_;
  bool primed_ = false;
  Transform state_;
  Eigen::Vector3d velocity_mm_s_ = Eigen::Vector3d::Zero();
};

}  // namespace dualeye
