// Constructed frames for the LED pipeline's tests: lights drawn as paper 004 sees them (a saturated white core
// in a halo of the light's colour, its fig. 5-6) at positions known by construction, and a camera to draw them
// with. Header-only, as the other test supports that only the LED tests use.
#pragma once

#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "dualeye/camera.hpp"
#include "dualeye/pose.hpp"
#include "engine/model/led_marker.hpp"

namespace dualeye::test {

// The paper's 800x600 stream from a camera about 80 degrees across.
inline CameraIntrinsics led_camera() {
  CameraIntrinsics c;
  c.width_px = 800;
  c.height_px = 600;
  c.fx_px = c.fy_px = 480;
  c.cx_px = 400;
  c.cy_px = 300;
  return c;
}

inline cv::Scalar bgr_of(led::LedColour colour) {
  switch (colour) {
    case led::LedColour::red: return {0, 0, 255};
    case led::LedColour::green: return {0, 255, 0};
    case led::LedColour::blue: return {255, 0, 0};
  }
  return {};
}

// A light at `centre` (sub-pixel, through cv::circle's fractional bits): a halo of its colour `halo` times the
// core's radius, then the white core.
inline void draw_light(cv::Mat& image, cv::Point2d centre, double core_radius_px, led::LedColour colour,
                       double halo = 2.5) {
  constexpr int kShift = 4;  // 1/16 px
  const cv::Point c(cvRound(centre.x * (1 << kShift)), cvRound(centre.y * (1 << kShift)));
  cv::circle(image, c, cvRound(halo * core_radius_px * (1 << kShift)), bgr_of(colour), cv::FILLED, cv::LINE_AA,
             kShift);
  cv::circle(image, c, cvRound(core_radius_px * (1 << kShift)), cv::Scalar(255, 255, 255), cv::FILLED, cv::LINE_AA,
             kShift);
}

inline cv::Mat camera_matrix(const CameraIntrinsics& c) {
  return (cv::Mat_<double>(3, 3) << c.fx_px, 0, c.cx_px, 0, c.fy_px, c.cy_px, 0, 0, 1);
}

// The lights' image positions from the pose, through the camera's distortion: where a real camera would see them.
inline std::vector<cv::Point2d> project_lights(const led::LedMarker& marker, const CameraIntrinsics& camera,
                                               const Transform& T_cam_marker) {
  std::vector<cv::Point3d> object;
  for (const led::Led& l : marker.leds) {
    const Eigen::Vector3d p = T_cam_marker.apply(l.position_mm);
    object.emplace_back(p.x(), p.y(), p.z());
  }
  std::vector<cv::Point2d> image;
  const cv::Mat distortion = camera.distortion.empty() ? cv::Mat() : cv::Mat(camera.distortion, true);
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), camera_matrix(camera), distortion, image);
  return image;
}

// A dark frame with the marker's lights drawn at the pose, each core's radius the emitter's diameter at its
// depth (a saturated emitter blooms to about twice its size), at least 2 px.
inline cv::Mat marker_frame(const led::LedMarker& marker, const CameraIntrinsics& camera,
                            const Transform& T_cam_marker, cv::Scalar background = {20, 25, 15}) {
  cv::Mat image(camera.height_px, camera.width_px, CV_8UC3, background);
  const std::vector<cv::Point2d> at = project_lights(marker, camera, T_cam_marker);
  for (std::size_t i = 0; i < at.size(); ++i) {
    const double depth = T_cam_marker.apply(marker.leds[i].position_mm).z();
    const double radius = std::max(2.0, camera.fx_px * marker.leds[i].diameter_mm / depth);
    draw_light(image, at[i], radius, marker.leds[i].colour);
  }
  return image;
}

}  // namespace dualeye::test
