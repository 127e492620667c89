// Rigid transforms named by their frames: T_a_b maps a point written in frame b into frame a,
// X_a = R * X_b + t. Translations are in millimetres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dualeye {

struct Transform {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // unit, Hamilton, kept with w >= 0
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();

  Eigen::Vector3d apply(const Eigen::Vector3d& X_b_mm) const { return rotation * X_b_mm + translation_mm; }
  Transform inverse() const {
    const Eigen::Quaterniond q_inv = rotation.conjugate();
    return {q_inv, -(q_inv * translation_mm)};
  }
  Eigen::Matrix3d rotation_matrix() const { return rotation.toRotationMatrix(); }
};

// T_a_c = T_a_b * T_b_c: reads like the algebra, inner frames must match.
inline Transform operator*(const Transform& T_a_b, const Transform& T_b_c) {
  return {(T_a_b.rotation * T_b_c.rotation).normalized(), T_a_b.apply(T_b_c.translation_mm)};
}

// The contract writes quaternions with w >= 0 (q and -q are the same rotation).
inline Eigen::Quaterniond canonical(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond n = q.normalized();
  if (n.w() < 0) n.coeffs() *= -1.0;
  return n;
}

// Angle of the rotation taking a to b, in degrees, in [0, 180].
double rotation_angle_deg(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// Roll/pitch/yaw in degrees (Z-Y-X intrinsic, Fossen's convention), from a rotation.
struct EulerDeg {
  double roll_deg = 0, pitch_deg = 0, yaw_deg = 0;
};
EulerDeg to_rpy_deg(const Eigen::Quaterniond& q);
Eigen::Quaterniond from_rpy_deg(const EulerDeg& rpy);

}  // namespace dualeye
