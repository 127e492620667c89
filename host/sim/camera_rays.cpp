#include "host/sim/camera_rays.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>

namespace dualeye::sim {
namespace {

void undistort_rows(const CameraIntrinsics& cam, int S, const cv::Range& rows, cv::Mat& rays) {
  const int cols = rays.cols;
  cv::Mat pixels(rows.size() * cols, 1, CV_64FC2), normalised;
  for (int r = rows.start; r < rows.end; ++r)
    for (int c = 0; c < cols; ++c)
      pixels.at<cv::Vec2d>((r - rows.start) * cols + c) = {(c + 0.5) / S - 0.5, (r + 0.5) / S - 0.5};
  // The default five iterations leave a quarter pixel of error at the corners of a strong lens.
  cv::undistortPoints(pixels, normalised, camera_matrix(cam), cv::Mat(cam.distortion), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-5));
  for (int r = rows.start; r < rows.end; ++r)
    for (int c = 0; c < cols; ++c) {
      const cv::Vec2d xy = normalised.at<cv::Vec2d>((r - rows.start) * cols + c);
      const Eigen::Vector3d ray = Eigen::Vector3d(xy[0], xy[1], 1).normalized();
      rays.at<cv::Vec3d>(r, c) = {ray.x(), ray.y(), ray.z()};
    }
}

}  // namespace

cv::Mat camera_matrix(const CameraIntrinsics& cam) {
  return (cv::Mat_<double>(3, 3) << cam.fx_px, 0, cam.cx_px, 0, cam.fy_px, cam.cy_px, 0, 0, 1);
}

cv::Mat sub_sample_rays(const CameraIntrinsics& cam, int S) {
  cv::Mat rays(cam.height_px * S, cam.width_px * S, CV_64FC3);
  // undistortPoints is serial and takes most of a second per camera at 3x3 sub-samples: share it out by rows.
  cv::parallel_for_(cv::Range(0, rays.rows), [&](const cv::Range& rows) { undistort_rows(cam, S, rows, rays); });
  return rays;
}

double field_radius(const CameraIntrinsics& cam) {
  const std::vector<cv::Point2d> corners{
      {-0.5, -0.5}, {cam.width_px - 0.5, -0.5}, {-0.5, cam.height_px - 0.5}, {cam.width_px - 0.5, cam.height_px - 0.5}};
  std::vector<cv::Point2d> normalised;
  cv::undistortPoints(corners, normalised, camera_matrix(cam), cv::Mat(cam.distortion), cv::noArray(), cv::noArray(),
                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-9));
  double most = 0;
  for (const cv::Point2d& p : normalised) most = std::max(most, std::hypot(p.x, p.y));
  return most;
}

}  // namespace dualeye::sim
