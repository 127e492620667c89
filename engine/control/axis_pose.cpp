#include "dualeye/control.hpp"

#include "dualeye/camera.hpp"

namespace dualeye {

AxisPose axis_pose(const Transform& T_H_marker, const Eigen::Quaterniond& R_H_marker_facing) {
  AxisPose pose;
  pose.x_mm = T_H_marker.translation_mm.x();
  pose.y_mm = T_H_marker.translation_mm.y();
  pose.z_mm = T_H_marker.translation_mm.z();
  pose.yaw_deg = marker_attitude_rpy_deg(T_H_marker.rotation, R_H_marker_facing).yaw_deg;
  return pose;
}

}  // namespace dualeye
