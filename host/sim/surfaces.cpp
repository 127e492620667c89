#include "host/sim/surfaces.hpp"

#include <cmath>

namespace dualeye::sim {
namespace {

// Rays closer than this to parallel with a cap or a rectangle miss it (they would meet it at infinity).
constexpr double kParallel = 1e-12;

// Keeps the nearer of `best` and a hit at t with the given normal, turned toward the camera: the inside of a
// rod and the back of a rectangle are lit like their outside.
void keep_nearer(Hit& best, const Paint& paint, double t, const Eigen::Vector3d& ray, const Eigen::Vector3d& normal) {
  if (best.paint && t >= best.t_mm) return;
  best = {&paint, t, normal.dot(ray) > 0 ? Eigen::Vector3d(-normal) : normal};
}

// Ray origin w = -from relative to the first cap; along the axis s = (w + t ray) . axis.
void hit_cylinder(const Eigen::Vector3d& ray, const Cylinder& rod, Hit& best) {
  const Eigen::Vector3d w = -rod.from_mm;
  const double ray_along = ray.dot(rod.axis), w_along = w.dot(rod.axis);
  const Eigen::Vector3d ray_across = ray - ray_along * rod.axis, w_across = w - w_along * rod.axis;
  const double a = ray_across.squaredNorm(), half_b = w_across.dot(ray_across);
  const double c = w_across.squaredNorm() - rod.radius_mm * rod.radius_mm;
  const double disc = half_b * half_b - a * c;
  if (a > kParallel && disc >= 0)
    for (const double t : {(-half_b - std::sqrt(disc)) / a, (-half_b + std::sqrt(disc)) / a}) {
      const double s = w_along + t * ray_along;
      if (t <= 0 || s < 0 || s > rod.length_mm) continue;
      keep_nearer(best, rod.paint, t, ray, (w_across + t * ray_across) / rod.radius_mm);
      break;  // the nearer root is in front and on the rod: the farther one is behind it
    }
  if (std::abs(ray_along) < kParallel) return;
  for (const double cap : {0.0, rod.length_mm}) {
    const double t = (cap - w_along) / ray_along;
    if (t > 0 && (w_across + t * ray_across).squaredNorm() <= rod.radius_mm * rod.radius_mm)
      keep_nearer(best, rod.paint, t, ray, cap == 0 ? Eigen::Vector3d(-rod.axis) : rod.axis);
  }
}

void hit_rectangle(const Eigen::Vector3d& ray, const Rectangle& panel, Hit& best) {
  const double facing = ray.dot(panel.normal);
  if (std::abs(facing) < kParallel) return;
  const double t = panel.center_mm.dot(panel.normal) / facing;
  if (t <= 0) return;
  const Eigen::Vector3d in_plane = ray * t - panel.center_mm;
  if (std::abs(in_plane.dot(panel.x_axis)) > panel.half_width_mm ||
      std::abs(in_plane.dot(panel.y_axis)) > panel.half_height_mm)
    return;
  keep_nearer(best, panel.paint, t, ray, panel.normal);
}

}  // namespace

Cylinder make_cylinder(const Eigen::Vector3d& from_mm, const Eigen::Vector3d& to_mm, double radius_mm,
                       const Paint& paint) {
  const Eigen::Vector3d along = to_mm - from_mm;
  return {from_mm, along.normalized(), along.norm(), radius_mm, paint};
}

Rectangle make_rectangle(const Transform& T_cam_rect, double width_mm, double height_mm, const Paint& paint) {
  const Eigen::Matrix3d R = T_cam_rect.rotation_matrix();
  return {T_cam_rect.translation_mm, R.col(0), R.col(1), R.col(2), width_mm / 2, height_mm / 2, paint};
}

Bound bound(const Cylinder& rod) { return {rod.from_mm, rod.from_mm + rod.axis * rod.length_mm, rod.radius_mm}; }

// Round the longer middle line: every point of the rectangle is within half its shorter side of it.
Bound bound(const Rectangle& panel) {
  const bool wide = panel.half_width_mm >= panel.half_height_mm;
  const Eigen::Vector3d half_line = wide ? Eigen::Vector3d(panel.x_axis * panel.half_width_mm)
                                         : Eigen::Vector3d(panel.y_axis * panel.half_height_mm);
  return {panel.center_mm - half_line, panel.center_mm + half_line,
          wide ? panel.half_height_mm : panel.half_width_mm};
}

void Candidates::clear() {
  balls.clear();
  rods.clear();
  panels.clear();
}

Hit nearest_hit(const Eigen::Vector3d& ray, const Candidates& candidates) {
  Hit best;
  // A sphere's normal is worked out for the nearest one alone, once the rods and panels had their say.
  const Ball* best_ball = nullptr;
  for (const Ball* ball : candidates.balls) {
    const double b = ray.dot(ball->center_mm);
    const double disc = b * b - (ball->center_mm.squaredNorm() - ball->radius_mm * ball->radius_mm);
    if (b <= 0 || disc < 0) continue;
    const double t = b - std::sqrt(disc);
    if (!best.paint || t < best.t_mm) best.paint = &ball->paint, best.t_mm = t, best_ball = ball;
  }
  const Paint* sphere_paint = best.paint;
  for (const Cylinder* rod : candidates.rods) hit_cylinder(ray, *rod, best);
  for (const Rectangle* panel : candidates.panels) hit_rectangle(ray, *panel, best);
  if (best_ball && best.paint == sphere_paint)
    best.normal = (ray * best.t_mm - best_ball->center_mm) / best_ball->radius_mm;
  return best;
}

}  // namespace dualeye::sim
