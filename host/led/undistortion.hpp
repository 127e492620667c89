// Paper 004, Algorithm 1 step 5 (distortion correction): every frame remapped into the distortion-free image of
// the same camera matrix, so pixels keep their focal length and the later steps (eq 2's f, eqs 3-4's centre)
// use the calibration's K as it is. The maps are computed once per calibration.
#pragma once

#include <opencv2/core.hpp>

#include "dualeye/camera.hpp"

namespace dualeye::led {

class Undistortion {
 public:
  // The frames' size is the camera's (width_px, height_px, which must be set).
  explicit Undistortion(const CameraIntrinsics& camera);

  // `out` is reallocated only when its size or type changes; without distortion it is `in` itself (no copy).
  void apply(const cv::Mat& in, cv::Mat& out) const;
  bool identity() const { return map1_.empty(); }

 private:
  cv::Mat map1_, map2_;
};

// The camera matrix K of the calibration as OpenCV's 3x3 double.
cv::Mat camera_matrix_of(const CameraIntrinsics& camera);

}  // namespace dualeye::led
