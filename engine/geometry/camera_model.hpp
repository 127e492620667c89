// OpenCV's lens model (pinhole + radial, tangential, thin-prism and tilt distortion), evaluated exactly as
// cv::projectPoints does, plus its iterative inverse.
#pragma once

#include <Eigen/Core>

#include "dualeye/camera.hpp"

namespace dualeye {

class CameraModel {
 public:
  // Throws std::invalid_argument for a distortion vector that is not 0, 4, 5, 8, 12 or 14 long, or
  // non-positive focal lengths or image size.
  explicit CameraModel(const CameraIntrinsics& intrinsics);

  // Undistorted normalised image coordinates (x/z, y/z) to a distorted pixel.
  Eigen::Vector2d distort_to_pixel(const Eigen::Vector2d& xy_norm) const;
  // Inverse of distort_to_pixel (fixed-point iteration, as cv::undistortPoints).
  Eigen::Vector2d undistort_pixel(const Eigen::Vector2d& pixel) const;
  // False when the point is not in front of the camera or outside the radius where the lens model is valid
  // (polynomial distortion folds back far outside the field of view and would put far points in the image).
  bool project(const Eigen::Vector3d& X_cam_mm, Eigen::Vector2d& pixel) const;

  // Normalised radius up to which the radial map is monotonic and which covers the image with a margin.
  double max_valid_radius() const { return max_valid_radius_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  // OpenCV's 14 coefficients (zero-padded) and the tilt matrix, for backends that re-evaluate distort_to_pixel.
  const double* distortion_coefficients() const { return k_; }
  const Eigen::Matrix3d& tilt_matrix() const { return tilt_; }

 private:
  CameraIntrinsics intrinsics_;
  double k_[14] = {};  // the distortion vector, zero-padded to OpenCV's 14
  Eigen::Matrix3d tilt_ = Eigen::Matrix3d::Identity();
  double max_valid_radius_ = 0;
};

}  // namespace dualeye
