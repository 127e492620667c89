#include "host/led/undistortion.hpp"

#include <algorithm>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace dualeye::led {

cv::Mat camera_matrix_of(const CameraIntrinsics& camera) {
  return (cv::Mat_<double>(3, 3) << camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
}

Undistortion::Undistortion(const CameraIntrinsics& camera) {
  const bool none = std::all_of(camera.distortion.begin(), camera.distortion.end(), [](double k) { return k == 0; });
  if (none) return;
  const cv::Mat K = camera_matrix_of(camera);
  // The new camera matrix is K itself: the undistorted image has the calibration's focal length and centre.
  // CV_16SC2 maps are OpenCV's fast fixed-point form for remap.
  cv::initUndistortRectifyMap(K, cv::Mat(camera.distortion, true), cv::Mat(), K,
                              cv::Size(camera.width_px, camera.height_px), CV_16SC2, map1_, map2_);
}

void Undistortion::apply(const cv::Mat& in, cv::Mat& out) const {
  if (identity()) {
    out = in;
    return;
  }
  cv::remap(in, out, map1_, map2_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
}

}  // namespace dualeye::led
