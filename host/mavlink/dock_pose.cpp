#include "host/mavlink/dock_pose.hpp"

#include <numbers>

namespace dualeye::mavlink {

std::array<float, 21> upper_triangle(const Eigen::Matrix<double, 6, 6>& covariance) {
  std::array<float, 21> out{};
  std::size_t k = 0;
  for (int row = 0; row < 6; ++row)
    for (int col = row; col < 6; ++col) out[k++] = static_cast<float>(covariance(row, col));
  return out;
}

VehicleInDock vehicle_in_dock(const Transform& T_H_marker, const Eigen::Quaterniond& R_H_marker_facing,
                              const PoseUncertainty& uncertainty, const Eigen::Quaterniond& R_H_cam) {
  const Transform T_D_marker{R_H_marker_facing.normalized(), Eigen::Vector3d::Zero()};
  const Transform T_D_H = T_D_marker * T_H_marker.inverse();
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;

  VehicleInDock out;
  out.position_m = T_D_H.translation_mm / 1000.0;
  const EulerDeg rpy = to_rpy_deg(T_D_H.rotation);
  out.roll_rad = rpy.roll_deg * kRadPerDeg;
  out.pitch_rad = rpy.pitch_deg * kRadPerDeg;
  out.yaw_rad = rpy.yaw_deg * kRadPerDeg;

  const Eigen::Matrix3d R_D_cam = T_D_H.rotation_matrix() * R_H_cam.normalized().toRotationMatrix();
  const Eigen::Vector3d sigma_m = uncertainty.sigma_mm / 1000.0;
  const double sigma_rad = uncertainty.sigma_deg * kRadPerDeg;
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  covariance.topLeftCorner<3, 3>() = R_D_cam * sigma_m.cwiseAbs2().asDiagonal() * R_D_cam.transpose();
  covariance.bottomRightCorner<3, 3>().diagonal().setConstant(sigma_rad * sigma_rad);
  out.covariance = upper_triangle(covariance);
  return out;
}

}  // namespace dualeye::mavlink
