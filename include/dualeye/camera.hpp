// Calibrated pinhole cameras with OpenCV's lens distortion model, and the stereo rig.
#pragma once

#include <vector>

#include "dualeye/pose.hpp"

namespace dualeye {

struct CameraIntrinsics {
  int width_px = 0, height_px = 0;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;  // the OpenCV camera matrix; no skew
  // OpenCV order: k1 k2 p1 p2 [k3 [k4 k5 k6 [s1 s2 s3 s4 [tau_x tau_y]]]]; 0, 4, 5, 8, 12 or 14 values.
  std::vector<double> distortion;
};

// Two cameras fixed on the vehicle. The left camera is the reference frame `cam`.
struct StereoRig {
  CameraIntrinsics left, right;
  Transform T_right_left;  // OpenCV stereoCalibrate's R, T: X_right = R * X_left + T, T in mm
  Transform T_H_cam;       // camera (left) frame into the vehicle frame H (x forward, y starboard, z down)
};

// The contract's default mounting: cam z = H x, cam x = H y, cam y = H z, at the vehicle origin.
Transform default_T_H_cam();

// Yaw, pitch and roll of the marker as dualeye prints them everywhere (track's columns, servo's JSON lines, dock's
// and servo's run.csv, the overlay; docs/frames.md): the marker's attitude relative to facing the vehicle
// squarely, R_H_marker * R_H_marker_facing^-1, as Z-Y-X angles about H's axes (Fossen's, to_rpy_deg). So a marker
// facing the vehicle squarely is 0, 0, 0; yaw is about H z (down), positive from x (forward) toward y
// (starboard), the sign of the yaw the controller regulates (axis_pose). R_H_marker_facing: the marker's attitude
// in H when it faces the vehicle squarely; the default marker frame then lies like the default camera frame.
EulerDeg marker_attitude_rpy_deg(const Eigen::Quaterniond& R_H_marker,
                                 const Eigen::Quaterniond& R_H_marker_facing = default_T_H_cam().rotation);

}  // namespace dualeye
