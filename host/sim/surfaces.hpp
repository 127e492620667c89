// What the renderer's rays can meet, in one camera's frame: the marker's spheres, its support rods (capped
// cylinders) and flat rectangles (a mount, an occluding plate). Rays start at the camera's centre, the origin of
// that frame, and are unit vectors; the nearest surface in front of the camera wins.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "dualeye/pose.hpp"

namespace dualeye::sim {

// How a surface reflects and emits; a hit names the surface it met by its paint.
struct Paint {
  Eigen::Vector3d albedo_bgr;
  Eigen::Vector3d emission_bgr = Eigen::Vector3d::Zero();  // an LED sphere's, at its centre, before the water
  bool glossy = false;                                     // takes the scene's Blinn-Phong highlight
};

struct Ball {
  Eigen::Vector3d center_mm;
  double radius_mm;
  Paint paint;
};

struct Cylinder {
  Eigen::Vector3d from_mm, axis;  // axis: unit, from the first cap to the second
  double length_mm, radius_mm;
  Paint paint;
};
Cylinder make_cylinder(const Eigen::Vector3d& from_mm, const Eigen::Vector3d& to_mm, double radius_mm,
                       const Paint& paint);

struct Rectangle {
  Eigen::Vector3d center_mm, x_axis, y_axis, normal;  // unit axes; the rectangle spans x and y
  double half_width_mm, half_height_mm;
  Paint paint;
};
// A width x height rectangle in the x-y plane of the frame T_cam_rect places, centred at its origin.
Rectangle make_rectangle(const Transform& T_cam_rect, double width_mm, double height_mm, const Paint& paint);

// Everything one camera may see this frame.
struct Surfaces {
  std::vector<Ball> balls;
  std::vector<Cylinder> rods;
  std::vector<Rectangle> panels;
};

// A capsule holding the whole surface, the points within radius_mm of the segment from..to: what the renderer
// tests against the cone of a tile's rays. Tighter than a bounding sphere round a long rod or a wide panel.
struct Bound {
  Eigen::Vector3d from_mm, to_mm;
  double radius_mm;
};
Bound bound(const Cylinder& rod);
Bound bound(const Rectangle& panel);

// The surfaces some rays may meet (those of one tile).
struct Candidates {
  std::vector<const Ball*> balls;
  std::vector<const Cylinder*> rods;
  std::vector<const Rectangle*> panels;
  bool empty() const { return balls.empty() && rods.empty() && panels.empty(); }
  void clear();
};

struct Hit {
  const Paint* paint = nullptr;  // the surface met; nullptr: none, the ray goes on into the water
  double t_mm = 0;               // distance from the camera along the unit ray
  Eigen::Vector3d normal;        // unit, on the ray's side of the surface
};

Hit nearest_hit(const Eigen::Vector3d& ray, const Candidates& candidates);

}  // namespace dualeye::sim
