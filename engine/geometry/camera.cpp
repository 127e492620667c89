#include "dualeye/camera.hpp"

namespace dualeye {

Transform default_T_H_cam() {
  // Rows are the H axes written in the camera frame: H x = cam z (forward), H y = cam x (starboard),
  // H z = cam y (down).
  Eigen::Matrix3d R_H_cam;
  R_H_cam << 0, 0, 1,
             1, 0, 0,
             0, 1, 0;
  return {canonical(Eigen::Quaterniond(R_H_cam)), Eigen::Vector3d::Zero()};
}

EulerDeg marker_attitude_rpy_deg(const Eigen::Quaterniond& R_H_marker, const Eigen::Quaterniond& R_H_marker_facing) {
  // Relative to facing and written in H, so each angle is about H's own axes whatever the marker frame's are.
  return to_rpy_deg(R_H_marker * R_H_marker_facing.conjugate());
}

}  // namespace dualeye
