#include "engine/geometry/sphere_projection.hpp"

#include <cmath>

namespace dualeye {
namespace {

// The tangent cone of the sphere is the set of directions d with (d.C)^2 >= |d|^2 (|C|^2 - r^2), i.e. the conic
// Q = C C^T - k I with k = |C|^2 - r^2, cut by the plane z = 1. Writing s = |(Cx, Cy)| and D = Cz^2 - r^2, the
// 2x2 block of -Q is k I - c c^T with eigenvalues D (along c, the radial direction) and k (across it). Completing
// the square gives the centre c Cz / D and the level r^2 k / D, hence the semi-axes r sqrt(k) / D (radial) and
// r / sqrt(D). D > 0 is exactly the condition that the cone stays short of 90 degrees from the optical axis.
bool silhouette_ellipse(const Eigen::Vector3d& C, double r, Ellipse& ellipse) {
  const double k = C.squaredNorm() - r * r;
  const double D = C.z() * C.z() - r * r;
  if (!(k > 0) || !(C.z() > 0) || !(D > 0)) return false;
  const Eigen::Vector2d c = C.head<2>();
  const double s = c.norm();
  ellipse.center = c * (C.z() / D);
  ellipse.major_axis = s > 0 ? Eigen::Vector2d(c / s) : Eigen::Vector2d::UnitX();
  ellipse.semi_major = r * std::sqrt(k) / D;
  ellipse.semi_minor = r / std::sqrt(D);
  return true;
}

}  // namespace

SphereSilhouette project_sphere(const CameraModel& camera, const Eigen::Vector3d& center_cam_mm, double radius_mm) {
  SphereSilhouette out;
  if (!silhouette_ellipse(center_cam_mm, radius_mm, out.ellipse_norm)) return out;

  const Ellipse& e = out.ellipse_norm;
  const Eigen::Vector2d minor_axis(-e.major_axis.y(), e.major_axis.x());
  const Eigen::Vector2d vertices[4] = {e.center + e.semi_major * e.major_axis, e.center - e.semi_major * e.major_axis,
                                       e.center + e.semi_minor * minor_axis, e.center - e.semi_minor * minor_axis};
  Eigen::Vector2d pixels[4];
  for (int i = 0; i < 4; ++i) {
    if (!camera.project(vertices[i].homogeneous(), pixels[i])) return out;
  }
  const Eigen::Vector2d centroid = 0.25 * (pixels[0] + pixels[1] + pixels[2] + pixels[3]);
  const double half_span_major = 0.5 * (pixels[0] - pixels[1]).norm();
  const double half_span_minor = 0.5 * (pixels[2] - pixels[3]).norm();
  // Equal area with the distorted ellipse through the four vertices, which is what the fitness counts.
  out.circle = {centroid.x(), centroid.y(), std::sqrt(half_span_major * half_span_minor)};
  out.visible = true;
  return out;
}

MarkerSilhouettes project_marker(const StereoModel& stereo, const Marker& marker, const Transform& T_cam_marker) {
  MarkerSilhouettes out;
  out[0].reserve(marker.spheres.size());
  out[1].reserve(marker.spheres.size());
  for (const Sphere& sphere : marker.spheres) {
    const Eigen::Vector3d center_cam_mm = T_cam_marker.apply(sphere.center_marker_mm);
    const double radius_mm = 0.5 * sphere.diameter_mm;
    out[0].push_back(project_sphere(stereo.left, center_cam_mm, radius_mm));
    out[1].push_back(project_sphere(stereo.right, stereo.T_right_left.apply(center_cam_mm), radius_mm));
  }
  return out;
}

}  // namespace dualeye
