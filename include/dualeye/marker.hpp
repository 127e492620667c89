// The passive 3D marker: coloured spheres at known positions, and the hue classes that find them.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace dualeye {

// A pixel belongs to the class when its saturation and value reach the minima and its hue lies in
// [hue_lo_deg, hue_hi_deg]; a range with lo > hi wraps through 0/360 (red).
struct HueClass {
  std::string name;
  double hue_lo_deg = 0, hue_hi_deg = 0;  // degrees, 0..360
  double sat_min = 0, val_min = 0;        // 0..1, OpenCV's HSV definition (s = (max-min)/max, v = max)
};

struct Sphere {
  std::string color;               // the name of a HueClass in Marker::classes
  int class_index = -1;            // index of that class in Marker::classes
  double diameter_mm = 0;
  Eigen::Vector3d center_marker_mm = Eigen::Vector3d::Zero();  // in the marker frame
};

struct Marker {
  std::string name;
  std::vector<Sphere> spheres;   // two or more
  std::vector<HueClass> classes;  // every class a sphere names (built-ins plus the file's own)
};

// red [340, 20], green [80, 160], blue [190, 260]; sat_min 0.35, val_min 0.15.
std::vector<HueClass> builtin_hue_classes();

// The same colours for the active (LED-lit) marker: the built-in hue ranges, but only bright, strongly saturated
// pixels (the glowing core), so that the dimmer glow the water scatters round a sphere is not counted as sphere.
std::vector<HueClass> active_hue_classes();

// std::invalid_argument naming the sphere ("spheres[1] and spheres[2] overlap: ...") unless the marker has 2 to
// kMaxSpheres spheres, each of a known hue class, a finite diameter in (0, kMaxSphereDiameterMm] and a centre
// within kMaxMarkerExtentMm of the marker's origin, no two of them overlapping (coincident centres included).
inline constexpr int kMaxSpheres = 16;
inline constexpr double kMaxSphereDiameterMm = 2000;
inline constexpr double kMaxMarkerExtentMm = 10000;
void validate(const Marker& marker);

// The marker of the contract's example (red, green, blue; 40 mm), the default for render and tests.
Marker default_marker();

}  // namespace dualeye
