// The pose ArduSub is sent: the vehicle in the dock frame D, in the units and frames of VISION_POSITION_ESTIMATE.
//
// D has its origin at the marker's origin and the axes the vehicle frame H has (x forward, y starboard, z down)
// when the vehicle faces the marker squarely: T_D_marker = {R_H_marker_facing, 0}, so T_D_H = T_D_marker *
// inverse(T_H_marker). x points toward the dock, z down: the local NED-like frame ArduSub's EKF takes from an
// external navigation source. A vehicle facing the marker squarely 600 mm away, the marker 67 mm above its
// origin, is at (-0.6, 0, +0.067) m with roll = pitch = yaw = 0.
#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dualeye/pose.hpp"
#include "dualeye/tracker.hpp"

namespace dualeye::mavlink {

struct VehicleInDock {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // H's origin in D
  double roll_rad = 0, pitch_rad = 0, yaw_rad = 0;       // ZYX (yaw, pitch, roll) Euler angles of R_D_H
  // MAVLink's upper-right triangle, row-major, of the 6x6 covariance of (x, y, z, roll, pitch, yaw): the
  // position block the tracker's per-axis spread (left camera frame) turned into D, in m^2; the angle block
  // the spread's angle squared on each axis, in rad^2; no cross terms.
  std::array<float, 21> covariance{};
};

// T_H_marker: the marker in H (mm). R_H_cam: the left camera's attitude in H, the frame `uncertainty` is in.
VehicleInDock vehicle_in_dock(const Transform& T_H_marker, const Eigen::Quaterniond& R_H_marker_facing,
                              const PoseUncertainty& uncertainty, const Eigen::Quaterniond& R_H_cam);

// The upper-right triangle of a symmetric 6x6, row-major: the 21 numbers MAVLink's pose covariances carry.
std::array<float, 21> upper_triangle(const Eigen::Matrix<double, 6, 6>& covariance);

}  // namespace dualeye::mavlink
