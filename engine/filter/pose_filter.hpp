// A temporal filter on the tracker's pose: a constant-velocity alpha-beta filter on translation and a slerp
// low-pass on rotation, with a gate that restarts it on a jump (re-acquisition after a false peak or a loss).
// Not yet wired to config or the pose output: the raw GA pose stays what the tracker reports.
#pragma once

#include "dualeye/pose.hpp"

namespace dualeye {

struct PoseFilterParams {
  double alpha = 0.5;           // position gain on the innovation, (0, 1]
  double beta = 0.1;            // velocity gain, (0, 2): beta < 4 - 2 alpha keeps the filter stable
  double rotation_alpha = 0.5;  // slerp fraction towards each new rotation, (0, 1]
  double gate_mm = 20;          // innovation beyond this restarts the filter at the measurement, mm
  double gate_deg = 15;         // rotation jump beyond this restarts it, degrees
};

// Steady-state ratio of filtered to measured position standard deviation for white measurement noise
// (the alpha-beta filter's variance reduction, sqrt((2a^2 + 2b - 3ab) / (a (4 - 2a - b)))).
double alpha_beta_noise_ratio(double alpha, double beta);

class PoseFilter {
 public:
  // Throws std::invalid_argument naming the parameter for a value out of its range.
  explicit PoseFilter(const PoseFilterParams& params);
  // One frame `dt_s` (> 0) after the last. Undetected frames restart the filter and pass the pose through, so
  // a lost marker is never extrapolated. Poses: T_cam_marker, mm.
  Transform update(const Transform& measured, bool detected, double dt_s);
  void reset() { primed_ = false; }

 private:
  PoseFilterParams params_;
  bool primed_ = false;
  Transform state_;
  Eigen::Vector3d velocity_mm_s_ = Eigen::Vector3d::Zero();
};

}  // namespace dualeye
