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

}  // namespace dualeye
