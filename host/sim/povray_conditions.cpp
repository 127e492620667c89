// The POV-Ray corpus' conditions: each a trajectory and the scene text that makes its look.
#include "host/sim/povray.hpp"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "host/sim/sway.hpp"

namespace dualeye::sim {
namespace {

// The vehicle lamp just above the cameras (y is down), falling off with the square of the distance (1 at 650 mm),
// and daylight from the surface far above: with little ambient light the spheres' limbs go dark. Daylight does not
// scatter in a medium (media_interaction off): it would double the medium's cost for a veil the lamp already makes.
std::string lamp_and_daylight(double lamp, double daylight) {
  std::ostringstream out;
  out << "light_source { <0, -90, -10> color rgb " << lamp << " fade_distance 650 fade_power 2 }\n"
      << "light_source { <0, -5000, 1500> color rgb " << daylight
      << " parallel point_at <0, 0, 700> media_interaction off }\n";
  return out.str();
}

// Water seen behind the marker: brighter toward the surface (up, -y), a desaturated blue-green that no hue class
// takes for a sphere; `brightness` scales it.
std::string water_background(double brightness) {
  std::ostringstream out;
  out << "sky_sphere { pigment { gradient y color_map { [0 rgb " << brightness << " * <0.22, 0.30, 0.29>] [1 rgb "
      << brightness << " * <0.05, 0.075, 0.072>] } scale 0.8 translate <0, -0.4, 0> } }\n";
  return out.str();
}

// Pool water's look, which the other conditions change: diffuse paint with a small highlight, the lamp by the
// cameras, daylight from above, the water gradient behind.
PovCondition pool_look(std::string name, std::string description, const Sway& sway) {
  PovCondition c;
  c.name = std::move(name);
  c.description = std::move(description);
  c.T_cam_marker = sway;
  c.lights = lamp_and_daylight(1.15, 0.15);
  c.finish = "ambient 0.06 diffuse 0.85 phong 0.25 phong_size 60";
  c.background = water_background(1);
  return c;
}

PovCondition pool() {
  return pool_look("pov-pool",
                   "POV-Ray: clear pool water, diffuse paint with a small highlight, lamp by the cameras, "
                   "around 620 mm",
                   Sway{{0, 15, 620}, {40, 20, 40}, {8, 6, 10}});
}

PovCondition glossy() {
  PovCondition c =
      pool_look("pov-glossy", "POV-Ray: glossy paint, strong sharp highlights that saturate white, around 700 mm",
                Sway{{0, 10, 700}, {40, 20, 40}, {8, 6, 10}});
  c.lights = lamp_and_daylight(1.3, 0.15);
  c.finish = "ambient 0.06 diffuse 0.7 phong 1 phong_size 40 specular 0.9 roughness 0.002";
  return c;
}

PovCondition dim() {
  PovCondition c = pool_look("pov-dim", "POV-Ray: weak lamp and little daylight, marker far away at 850 mm",
                             Sway{{0, 20, 850}, {40, 20, 30}, {8, 6, 10}});
  c.lights = lamp_and_daylight(0.4, 0.05);
  c.finish = "ambient 0.03 diffuse 0.85 phong 0.25 phong_size 60";
  c.background = water_background(0.45);
  return c;
}

PovCondition turbid() {
  PovCondition c = pool_look("pov-turbid",
                             "POV-Ray: turbid water, a scattering and absorbing medium: spheres fade behind a veil, "
                             "around 560 mm",
                             Sway{{0, 20, 560}, {40, 20, 30}, {8, 6, 10}});
  c.lights = lamp_and_daylight(1.4, 0.15);
  c.background = water_background(0.6);
  // Per mm: the lamp's light scattered by silt (grey, isotropic) and absorbed by the water (red most): about a
  // third of the spheres' light is lost on the way to the cameras, and the scattered light is the veil. One
  // sample per ray (method 2) keeps it near the other conditions' cost.
  c.medium =
      "media { method 2 intervals 1 samples 1 absorption rgb <0.0006, 0.0004, 0.0004> "
      "scattering { 1, rgb 0.00015 } }";
  return c;
}

PovCondition defocus() {
  PovCondition c =
      pool_look("pov-defocus", "POV-Ray: focal blur, the lens focused 120 mm behind the marker, around 650 mm",
                Sway{{0, 15, 650}, {40, 20, 30}, {8, 6, 10}});
  // Measured on a bright sphere at 650 mm: the silhouette's edge rises from 10 % to 90 % over 2.8 px (1.5 px in
  // focus), about a Gaussian PSF of sigma 1 px. (POV-Ray's aperture blurs less than a thin lens of that diameter
  // would.) Few samples: the adaptive sampler adds them where the blur varies, at the silhouettes.
  c.aperture_mm = 40;
  c.blur_samples_min = 4;
  c.blur_samples_max = 16;
  c.focus_offset_mm = 120;
  return c;
}

std::string known_names() {
  std::string names;
  for (const PovCondition& c : povray_conditions()) names += (names.empty() ? "" : ", ") + c.name;
  return names;
}

}  // namespace

const std::vector<PovCondition>& povray_conditions() {
  static const std::vector<PovCondition> conditions = {pool(), glossy(), dim(), turbid(), defocus()};
  return conditions;
}

std::string pixel_encoding(const PovCondition& c) { return c.file_gamma == "1.0" ? "linear" : "srgb"; }

const PovCondition& find_povray_condition(const std::string& name) {
  for (const PovCondition& c : povray_conditions())
    if (c.name == name) return c;
  throw std::invalid_argument("unknown POV-Ray condition '" + name + "' (known: " + known_names() + ")");
}

}  // namespace dualeye::sim
