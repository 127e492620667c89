#include "dualeye/pose.hpp"

#include <cmath>
#include <numbers>

namespace dualeye {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

double rotation_angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond delta = (a.conjugate() * b).normalized();
  // |w| folds q and -q together, so the answer is the short way round, in [0, 180].
  return 2.0 * std::atan2(delta.vec().norm(), std::abs(delta.w())) * kDegPerRad;
}

EulerDeg to_rpy_deg(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.normalized().toRotationMatrix();
  const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
  EulerDeg out;
  out.pitch_deg = std::atan2(-R(2, 0), cos_pitch) * kDegPerRad;
  if (cos_pitch > 1e-9) {
    out.roll_deg = std::atan2(R(2, 1), R(2, 2)) * kDegPerRad;
    out.yaw_deg = std::atan2(R(1, 0), R(0, 0)) * kDegPerRad;
  } else {
    // Gimbal lock: only roll -/+ yaw is defined, so all of it is given to roll.
    out.roll_deg = std::atan2(-R(1, 2), R(1, 1)) * kDegPerRad;
    out.yaw_deg = 0;
  }
  return out;
}

Eigen::Quaterniond from_rpy_deg(const EulerDeg& rpy) {
  const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy.yaw_deg / kDegPerRad, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.pitch_deg / kDegPerRad, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.roll_deg / kDegPerRad, Eigen::Vector3d::UnitX());
  return canonical(q);
}

}  // namespace dualeye
