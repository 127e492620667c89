// Paper 004, section II.L: "the velocities are obtained with a simple derivative ... and then are filtered
// using a first order filter". The derivative is taken between successive estimates at the source's frame times
// (not a fixed rate: a frame without an estimate lengthens the step), and the filter is the first-order low-pass
// tau v' + v = u discretised exactly for each step: v += (1 - exp(-dt / tau)) (u - v). Its response to a step of
// u from 0 is therefore 1 - exp(-t / tau) at every sample, whatever the steps.
#pragma once

#include <optional>

#include <Eigen/Core>

namespace dualeye::led {

class VelocityFilter {
 public:
  explicit VelocityFilter(double time_constant_s) : tau_s_(time_constant_s) {}

  // The filtered velocity after the estimate `position` at `time_s`, units per second; zero at the first
  // estimate (nothing to differentiate yet) and when the time does not move on.
  Eigen::Vector3d update(double time_s, const Eigen::Vector3d& position);
  void reset() { last_.reset(); velocity_.setZero(); }

 private:
  struct Sample {
    double time_s;
    Eigen::Vector3d position;
  };
  double tau_s_;
  std::optional<Sample> last_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace dualeye::led
