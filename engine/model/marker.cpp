#include "dualeye/marker.hpp"

namespace dualeye {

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
