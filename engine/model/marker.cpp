#include "dualeye/marker.hpp"

namespace dualeye {

std::vector<HueClass> builtin_hue_classes() {
  return {
      {"red", 340, 20, 0.35, 0.15},
      {"green", 80, 160, 0.35, 0.15},
      {"blue", 190, 260, 0.35, 0.15},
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
