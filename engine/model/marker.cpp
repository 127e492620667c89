#include "dualeye/marker.hpp"

#include <stdexcept>
#include <string>

#include "engine/model/shown.hpp"

namespace dualeye {
namespace {

std::string sphere_name(std::size_t i) { return "spheres[" + std::to_string(i) + "]"; }

void check_sphere(const Marker& marker, std::size_t i) {
  const Sphere& s = marker.spheres[i];
  const std::string name = sphere_name(i);
  if (s.class_index < 0 || s.class_index >= static_cast<int>(marker.classes.size()))
    throw std::invalid_argument(name + ".color '" + s.color + "' has no hue class");
  if (!(s.diameter_mm > 0 && s.diameter_mm <= kMaxSphereDiameterMm))
    throw std::invalid_argument(name + ".diameter_mm must be in (0, " + shown(kMaxSphereDiameterMm) + "], got " +
                                shown(s.diameter_mm));
  if (!(s.center_marker_mm.allFinite() && s.center_marker_mm.norm() <= kMaxMarkerExtentMm))
    throw std::invalid_argument(name + ".center_mm must lie within " + shown(kMaxMarkerExtentMm) +
                                " mm of the marker's origin");
}

// Two spheres that overlap (or share a centre) cannot both show their disks; the tracker would never detect them.
void check_apart(const Marker& marker, std::size_t i, std::size_t j) {
  const Sphere &a = marker.spheres[i], &b = marker.spheres[j];
  const double distance = (a.center_marker_mm - b.center_marker_mm).norm();
  const double touching = (a.diameter_mm + b.diameter_mm) / 2;
  if (distance < touching)
    throw std::invalid_argument(sphere_name(i) + " and " + sphere_name(j) + " overlap: centres " + shown(distance) +
                                " mm apart, radii " + shown(a.diameter_mm / 2) + " + " + shown(b.diameter_mm / 2) +
                                " mm");
}

}  // namespace

void validate(const Marker& marker) {
  const std::size_t count = marker.spheres.size();
  if (count < 2 || count > static_cast<std::size_t>(kMaxSpheres))
    throw std::invalid_argument("spheres: expected 2 to " + std::to_string(kMaxSpheres) + " spheres, got " +
                                std::to_string(count));
  for (std::size_t i = 0; i < count; ++i) check_sphere(marker, i);
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) check_apart(marker, i, j);
}

std::vector<HueClass> builtin_hue_classes() {
  return {
      {"red", 340, 20, 0.35, 0.15},
      {"green", 80, 160, 0.35, 0.15},
      {"blue", 190, 260, 0.35, 0.15},
  };
}

// Measured on the renderer's active-dark scenario (600 mm, turbid, lamp nearly off): the disks' inner 95 % are at
// v >= 0.68 (red, the colour the water eats first) and s >= 0.87; the glow just outside the rim (1.05-1.2 radii,
// what the fitness's ring sees) reaches v 0.18 (red) to 0.26 (green), the dark water 0.09. val_min 0.5 lies between
// with margin both ways; it also tracked better than 0.45 (median error 0.38 against 0.76 mm over the 15 scored
// frames of test_render_effects). The glow keeps the sphere's hue and much of its saturation, so saturation cannot
// cut it; sat_min 0.5 keeps out grey backscatter and glare. The hues are the built-in ones: the LEDs shine through
// the paint.
std::vector<HueClass> active_hue_classes() {
  return {
      {"red", 340, 20, 0.5, 0.5},
      {"green", 80, 160, 0.5, 0.5},
      {"blue", 190, 260, 0.5, 0.5},
  };
}

Marker default_marker() {
  Marker marker;
  marker.name = "rgb-three-sphere";
  marker.classes = builtin_hue_classes();
  // The built-ins are listed red, green, blue, so the class index is the sphere's position here.
  marker.spheres = {
      {"red", 0, 40, Eigen::Vector3d(-60, 0, 0)},
      {"green", 1, 40, Eigen::Vector3d(0, -60, -20)},
      {"blue", 2, 40, Eigen::Vector3d(60, 0, 0)},
  };
  return marker;
}

}  // namespace dualeye
