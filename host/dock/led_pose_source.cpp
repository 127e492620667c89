#include "host/dock/led_pose_source.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <utility>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "dualeye/camera.hpp"
#include "host/led/disposition.hpp"
#include "host/led/pnp_estimator.hpp"

namespace dualeye::dock {
namespace {

led::LedParams with_method(led::LedParams params, const std::string& method) {
  params.method = method;
  return params;
}

// The marker's attitude in the camera frame for a relative heading `yaw_deg` of a level vehicle (the marker
// upright): R_H_marker = Rz(yaw) R_H_marker_facing, as axis_pose reads yaw back.
Eigen::Quaterniond attitude_from_yaw(double yaw_deg, const Transform& T_H_cam) {
  const Eigen::Quaterniond R_H_marker =
      Eigen::Quaterniond(Eigen::AngleAxisd(yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())) *
      default_T_H_cam().rotation;
  return canonical(T_H_cam.rotation.conjugate() * R_H_marker);
}

cv::Scalar bgr_of(led::LedColour colour) {
  switch (colour) {
    case led::LedColour::red: return {60, 60, 255};
    case led::LedColour::green: return {60, 255, 60};
    case led::LedColour::blue: return {255, 120, 60};
  }
  return {255, 255, 255};
}

}  // namespace

LedPoseSource::LedPoseSource(const DockScenario& scenario, led::LedParams params, const std::string& method,
                             std::uint64_t seed)
    : name_(method == led::kPnpMethod ? kLedPnpEstimator : kLedPaperEstimator),
      pnp_(method == led::kPnpMethod),
      T_H_cam_(scenario.scene.rig.T_H_cam),
      marker_(scenario.led_scene.marker),
      pipeline_(scenario.led_scene.camera, scenario.led_scene.marker, with_method(std::move(params), method)),
      imu_rng_(seed ^ 0x1A2B3C4D5E6F7081ULL) {}  // the IMU's noise apart from the world's, same seed

void LedPoseSource::estimate(const WorldFrame& world, DockFrame& row) {
  last_ = pipeline_.process(world.led_image, row.time_s);
  // The IMU reads every frame, marker seen or not.
  const double imu_yaw_deg = world.truth.yaw_deg + imu_noise_deg_(imu_rng_);
  if (last_.identified) T_cam_marker_held_ = last_.T_cam_marker;
  if (!pnp_) T_cam_marker_held_.rotation = attitude_from_yaw(imu_yaw_deg, T_H_cam_);
  row.detected = last_.identified;
  row.fitness = static_cast<double>(last_.lights) / marker_.leds.size();
  row.T_cam_marker_estimate = T_cam_marker_held_;
  row.estimate = axis_pose(T_H_cam_ * T_cam_marker_held_, default_T_H_cam().rotation);
}

double LedPoseSource::detect_threshold() const {
  return static_cast<double>(pnp_ ? led::kMinPnpLights : led::kMinPaperLights) / marker_.leds.size();
}

// The undistorted frame the lights were found in: every candidate ringed grey, the identified lights in their
// colour with their names, and the frame's numbers.
cv::Mat LedPoseSource::overlay(const WorldFrame&, const DockFrame& row) const {
  cv::Mat canvas = pipeline_.undistorted().clone();
  const std::vector<led::LedCandidate>& candidates = pipeline_.candidates();
  for (const led::LedCandidate& c : candidates)
    cv::circle(canvas, c.blob.centre_px, static_cast<int>(std::lround(c.blob.radius_px + 6)), {160, 160, 160}, 1,
               cv::LINE_AA);
  for (std::size_t i = 0; i < last_.assignment.size(); ++i) {
    const int k = last_.assignment[i];
    if (k < 0) continue;
    const led::Blob& blob = candidates[k].blob;
    cv::circle(canvas, blob.centre_px, static_cast<int>(std::lround(blob.radius_px + 9)),
               bgr_of(marker_.leds[i].colour), 2, cv::LINE_AA);
    cv::putText(canvas, marker_.leds[i].name, blob.centre_px + cv::Point2d(blob.radius_px + 10, -6),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
  }
  char text[160];
  std::snprintf(text, sizeof text, "%s  frame %d  %.2f s  lights %d  H (%.0f, %.0f, %.0f) mm  yaw %.1f deg",
                name_.c_str(), row.frame, row.time_s, last_.lights, row.estimate.x_mm, row.estimate.y_mm,
                row.estimate.z_mm, row.estimate.yaw_deg);
  cv::putText(canvas, text, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 3, cv::LINE_AA);
  cv::putText(canvas, text, {10, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {255, 255, 255}, 1, cv::LINE_AA);
  return canvas;
}

}  // namespace dualeye::dock
