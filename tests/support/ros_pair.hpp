// A stereo rig written as a ROS camera_calibration pair (left.yaml, right.yaml), its rectification computed
// independently of dualeye's reader: cv::stereoRectify, as the ROS calibrator (camera_calibration) computes it,
// with the rig's T in metres as ROS has it.
#pragma once

#include <sstream>
#include <string>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"
#include "support/test_support.hpp"

namespace dualeye::test {

struct RosPairText {
  std::string left, right;
};

inline std::string ros_matrix(const cv::Mat& m) {
  std::ostringstream text;
  text.precision(17);  // round-trips every double, so the reader sees the rectification stereoRectify computed
  text << "\n  rows: " << m.rows << "\n  cols: " << m.cols << "\n  data: [";
  for (int i = 0; i < m.rows * m.cols; ++i) text << (i ? ", " : "") << m.at<double>(i / m.cols, i % m.cols);
  return text.str() + "]\n";
}

inline std::string ros_camera_info(const std::string& name, const CameraIntrinsics& camera, const cv::Mat& R,
                                   const cv::Mat& P) {
  const cv::Mat K = (cv::Mat_<double>(3, 3) << camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  const cv::Mat D = cv::Mat(camera.distortion, true).reshape(1, 1);
  return "image_width: " + std::to_string(camera.width_px) + "\nimage_height: " + std::to_string(camera.height_px) +
         "\ncamera_name: " + name + "\ncamera_matrix:" + ros_matrix(K) +
         "distortion_model: " + (camera.distortion.size() == 8 ? "rational_polynomial" : "plumb_bob") +
         "\ndistortion_coefficients:" + ros_matrix(D) + "rectification_matrix:" + ros_matrix(R) +
         "projection_matrix:" + ros_matrix(P);
}

inline RosPairText ros_pair_of(const StereoRig& rig) {
  const auto camera_matrix = [](const CameraIntrinsics& c) {
    return cv::Mat((cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1));
  };
  const Eigen::Matrix3d R = rig.T_right_left.rotation_matrix();
  cv::Mat R_cv(3, 3, CV_64F), T_m(3, 1, CV_64F);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_cv.at<double>(r, c) = R(r, c);
    T_m.at<double>(r) = rig.T_right_left.translation_mm[r] / 1000;
  }
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(camera_matrix(rig.left), cv::Mat(rig.left.distortion, true), camera_matrix(rig.right),
                    cv::Mat(rig.right.distortion, true), cv::Size(rig.left.width_px, rig.left.height_px), R_cv, T_m,
                    R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  return {ros_camera_info("left", rig.left, R1, P1), ros_camera_info("right", rig.right, R2, P2)};
}

// The pair written as <dir>/left.yaml and <dir>/right.yaml; returns "left,right" as --calib takes it.
inline std::string write_ros_pair(const RosPairText& pair, const std::string& dir) {
  write_text(dir + "/left.yaml", pair.left);
  write_text(dir + "/right.yaml", pair.right);
  return dir + "/left.yaml," + dir + "/right.yaml";
}

}  // namespace dualeye::test
