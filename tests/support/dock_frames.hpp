// Poses written by hand from the frames' definitions, for the MAVLink tests' truth (independent of the code under
// test): the default camera mounting, elementary rotations, and the marker as a vehicle placed in the dock frame
// D sees it.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dualeye/pose.hpp"

namespace dualeye::test {

// The default mounting written out: H x = cam z, H y = cam x, H z = cam y. The marker faces the vehicle squarely
// lying like that camera frame, so this is also R_H_marker_facing.
inline Eigen::Matrix3d R_H_cam_matrix() {
  Eigen::Matrix3d R;
  R << 0, 0, 1,  //
      1, 0, 0,   //
      0, 1, 0;
  return R;
}

inline Eigen::Matrix3d Rz(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}
inline Eigen::Matrix3d Ry(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
inline Eigen::Matrix3d Rx(double a) {
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  return R;
}

// The marker seen from a vehicle at p_D_m (m) with attitude R_D_H in D (T_D_marker = {R_facing, 0}):
// R_H_marker = R_D_H^T R_facing, t = R_D_H^T (0 - p) in mm.
inline Transform marker_seen_from(const Eigen::Matrix3d& R_D_H, const Eigen::Vector3d& p_D_m) {
  return {Eigen::Quaterniond(R_D_H.transpose() * R_H_cam_matrix()), R_D_H.transpose() * (-p_D_m * 1000.0)};
}

}  // namespace dualeye::test
