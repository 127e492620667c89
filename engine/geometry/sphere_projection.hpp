// The image of a sphere. Its exact pinhole silhouette is an ellipse (a conic of the tangent cone); the fitness
// uses an equal-area circle through the lens model. docs/geometry.md states the error of that circle.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "dualeye/marker.hpp"
#include "dualeye/pose.hpp"
#include "engine/geometry/camera_model.hpp"

namespace dualeye {

// In the undistorted normalised image plane (z = 1).
struct Ellipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d major_axis = Eigen::Vector2d::UnitX();  // unit vector
  double semi_major = 0, semi_minor = 0;
};

struct Circle {
  double cx_px = 0, cy_px = 0, r_px = 0;  // pixel coordinates, pixel centres at integers (OpenCV)
};

struct SphereSilhouette {
  bool visible = false;  // false: behind the camera, enclosing it, or outside the lens model's valid range
  Ellipse ellipse_norm;  // exact silhouette before distortion
  Circle circle;         // the ellipse's four vertices through the lens model: centroid, geometric-mean radius
};

SphereSilhouette project_sphere(const CameraModel& camera, const Eigen::Vector3d& center_cam_mm, double radius_mm);

// Both cameras of a rig, ready to project.
struct StereoModel {
  CameraModel left, right;
  Transform T_right_left;
};

// silhouettes[camera][sphere] of the marker at T_cam_marker; camera 0 left, 1 right.
using MarkerSilhouettes = std::array<std::vector<SphereSilhouette>, 2>;
MarkerSilhouettes project_marker(const StereoModel& stereo, const Marker& marker, const Transform& T_cam_marker);

}  // namespace dualeye
