#include "host/io/overlay_drawing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "dualeye/camera.hpp"

namespace dualeye {
namespace {

// Dashed as in the papers' figures, so the image under the model stays visible; dashes about 7 px long at any
// radius, at least 8 round the circle, each on a dark edge so it stands out from the water too. Drawn without
// anti-aliasing: a blended edge pixel of the outline over the sphere could take the sphere's own hue.
void dashed_circle(cv::Mat& image, double cx_px, double cy_px, double r_px, const cv::Scalar& colour) {
  constexpr double kPeriodPx = 12, kDashFraction = 0.6;
  constexpr int kShift = 4;  // sub-pixel centre and radius, in 1/16 px
  constexpr double kScale = 1 << kShift;
  const int dashes = std::max(8, cvRound(2 * CV_PI * r_px / kPeriodPx));
  const double step_deg = 360.0 / dashes;
  const cv::Point centre(cvRound(cx_px * kScale), cvRound(cy_px * kScale));
  const cv::Size axes(cvRound(r_px * kScale), cvRound(r_px * kScale));
  for (const auto& [pen, width] : {std::pair{cv::Scalar(20, 20, 20), 4}, std::pair{colour, 2}})
    for (int k = 0; k < dashes; ++k)
      cv::ellipse(image, centre, axes, 0, k * step_deg, (k + kDashFraction) * step_deg, pen, width, cv::LINE_8,
                  kShift);
}

// White on a black edge, readable on any water.
void label(cv::Mat& image, const std::string& text, cv::Point at, double scale) {
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {0, 0, 0}, 4, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, {255, 255, 255}, 1, cv::LINE_AA);
}

// The marker's axes in one view, as long as the marker is wide, when its origin is in front of the camera.
void draw_axes(cv::Mat& view, const CameraIntrinsics& camera, const Transform& T_view_marker, double length_mm) {
  if (T_view_marker.translation_mm.z() <= 1) return;
  const cv::Matx33d K(camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  const Eigen::AngleAxisd axis_angle(T_view_marker.rotation);
  const Eigen::Vector3d r = axis_angle.axis() * axis_angle.angle();
  const Eigen::Vector3d& t = T_view_marker.translation_mm;
  cv::drawFrameAxes(view, K, camera.distortion, cv::Vec3d(r.x(), r.y(), r.z()), cv::Vec3d(t.x(), t.y(), t.z()),
                    static_cast<float>(length_mm), 2);
}

double marker_extent_mm(const Marker& marker) {
  double extent = 0;
  for (const Sphere& s : marker.spheres) extent = std::max(extent, s.center_marker_mm.norm() + s.diameter_mm / 2);
  return extent;
}

}  // namespace

cv::Scalar outline_colour(const HueClass& hue) {
  const double centre_deg = hue.hue_lo_deg <= hue.hue_hi_deg
                                ? (hue.hue_lo_deg + hue.hue_hi_deg) / 2
                                : std::fmod((hue.hue_lo_deg + hue.hue_hi_deg + 360) / 2, 360);
  const double opposite_deg = std::fmod(centre_deg + 180, 360);
  cv::Mat hsv(1, 1, CV_8UC3, cv::Scalar(opposite_deg / 2, 255, 255)), bgr;  // OpenCV's 8-bit hue is 0..180
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  const cv::Vec3b c = bgr.at<cv::Vec3b>(0, 0);
  return {double(c[0]), double(c[1]), double(c[2])};
}

cv::Mat draw_overlay(const cv::Mat& left, const cv::Mat& right, const Tracker& tracker, const OverlayFrame& f) {
  cv::Mat canvas;
  cv::hconcat(left, right, canvas);
  const StereoRig& rig = tracker.rig();
  const Marker& marker = tracker.marker();
  // Each view is drawn in its own half, so a line near the edge is clipped there rather than spilling over.
  cv::Mat views[2] = {canvas.colRange(0, left.cols), canvas.colRange(left.cols, canvas.cols)};
  for (const ProjectedSphere& sphere : tracker.project(f.T_cam_marker)) {
    const int index = marker.spheres.at(sphere.sphere).class_index;
    if (!sphere.visible || index < 0 || index >= static_cast<int>(marker.classes.size())) continue;
    dashed_circle(views[sphere.camera], sphere.cx_px, sphere.cy_px, sphere.r_px, outline_colour(marker.classes[index]));
  }
  const double length_mm = marker_extent_mm(marker);
  draw_axes(views[0], rig.left, f.T_cam_marker, length_mm);
  draw_axes(views[1], rig.right, rig.T_right_left * f.T_cam_marker, length_mm);
  for (int view = 0; view < 2; ++view) label(views[view], view == 0 ? "L" : "R", {views[view].cols - 30, 30}, 0.8);

  const Transform T_H_marker = rig.T_H_cam * f.T_cam_marker;
  const Eigen::Vector3d& p = T_H_marker.translation_mm;
  const EulerDeg rpy = marker_attitude_rpy_deg(T_H_marker.rotation);
  char lines[3][96];
  std::snprintf(lines[0], sizeof lines[0], "frame %ld  t %.3f s  fitness %.3f  %s", f.frame, f.time_s, f.fitness,
                f.detected ? "detected" : "not detected");
  std::snprintf(lines[1], sizeof lines[1], "H: x %.1f  y %.1f  z %.1f mm", p.x(), p.y(), p.z());
  std::snprintf(lines[2], sizeof lines[2], "yaw %.1f  pitch %.1f  roll %.1f deg", rpy.yaw_deg, rpy.pitch_deg,
                rpy.roll_deg);
  for (int i = 0; i < 3; ++i) label(canvas, lines[i], {10, 24 + 24 * i}, 0.6);
  return canvas;
}

}  // namespace dualeye
