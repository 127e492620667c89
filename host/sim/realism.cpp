#include "host/sim/realism.hpp"

#include <stdexcept>

#include <Eigen/Geometry>

namespace dualeye::sim {
namespace {

// Neutral greys fall in no hue class, so the support adds nothing a class can claim: it only hides.
const Eigen::Vector3d kRodAlbedo = Eigen::Vector3d::Constant(0.35), kMountAlbedo = Eigen::Vector3d::Constant(0.12);
const Eigen::Vector3d kPlateAlbedo = Eigen::Vector3d::Constant(0.05);

// A rod from each sphere's centre (its end is inside the sphere, hidden) to a hub behind the marker, the
// mount plate just behind the hub in the marker's x-y plane.
void add_support(Scene& scene) {
  constexpr double kHubBehindMm = 40, kRodDiameterMm = 6, kMountGapMm = 5;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Sphere& s : scene.marker.spheres) centre += s.center_marker_mm;
  centre /= static_cast<double>(scene.marker.spheres.size());
  // The marker frame's +z points away from the cameras for a facing marker (docs/frames.md).
  const Eigen::Vector3d hub = centre + Eigen::Vector3d(0, 0, kHubBehindMm);
  for (const Sphere& s : scene.marker.spheres)
    scene.rods.push_back({s.center_marker_mm, hub, kRodDiameterMm, kRodAlbedo});
  Transform T_marker_mount;
  T_marker_mount.translation_mm = hub + Eigen::Vector3d(0, 0, kMountGapMm);
  scene.mount_panels.push_back({T_marker_mount, 120, 60, kMountAlbedo});
}

std::string known_names() {
  std::string names;
  for (const RealismKnob& k : realism_knobs()) names += (names.empty() ? "" : ", ") + k.name;
  return names;
}

}  // namespace

const std::vector<RealismKnob>& realism_knobs() {
  static const std::vector<RealismKnob> knobs = {
      // The simpler renderer: the lamp beside the cameras, little ambient light. (75, 0, 0) is midway
      // along the 150 mm baseline; 0.03 ambient leaves a limb the water's veil and hardly more.
      {"dark-limbs", "lamp between the cameras at (75, 0, 0) mm, ambient 0.03: the spheres' limbs go dark",
       [](Scene& s) {
         s.lighting.lamp_cam_mm = {75, 0, 0};
         s.lighting.ambient = 0.03;
       }},
      // Issue: Blinn-Phong, exponent about 40, 50-100 % of white; 0.6 times the lamp's falloff (2.4 at 650 mm)
      // clips the core white at 500-650 mm and leaves it at 60-90 % of white at 900 mm.
      {"highlights", "Blinn-Phong highlight of strength 0.6 and exponent 40: saturated, colourless cores",
       [](Scene& s) { s.highlight = {0.6, 40}; }},
      // Issue: optical blur, Gaussian PSF sigma 0.7-1.2 px; 1.0 is the middle.
      {"blur", "Gaussian PSF of sigma 1.0 px before the sensor", [](Scene& s) { s.optics.blur_sigma_px = 1.0; }},
      // Issue: JPEG quality 85, what a compressed camera stream typically delivers.
      {"jpeg", "JPEG round trip at quality 85 of each camera's frame", [](Scene& s) { s.optics.jpeg_quality = 85; }},
      // Issue: sensor noise sigma 3-5; 4 is the middle, twice the pool's.
      {"noise", "sensor noise sigma 4 grey levels", [](Scene& s) { s.water.noise_sigma = 4; }},
      // Issue: one sample per pixel, aliased edges.
      {"one-sample", "one sample per pixel: aliased silhouette edges", [](Scene& s) { s.supersampling = 1; }},
      // Issue: support rods and a mount that occlude; 6 mm rods and a 120 x 60 mm plate are a typical hand-made
      // marker's, the plate as wide as the marker and behind its spheres' rings.
      {"rods", "6 mm grey rods from each sphere to a hub 40 mm behind, a 120 x 60 mm dark mount plate behind it",
       add_support},
  };
  return knobs;
}

const RealismKnob& find_realism_knob(const std::string& name) {
  for (const RealismKnob& k : realism_knobs())
    if (k.name == name) return k;
  throw std::invalid_argument("unknown realism knob '" + name + "' (known: " + known_names() + "; or all)");
}

void apply_realism(Scene& scene, const std::string& names) {
  if (names == "all") {
    for (const RealismKnob& k : realism_knobs()) k.apply(scene);
    return;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = names.find(',', start);
    find_realism_knob(names.substr(start, comma - start)).apply(scene);
    if (comma == std::string::npos) return;
    start = comma + 1;
  }
}

std::vector<Panel> occluding_plate(const Scene& scene, const Transform& T_cam_marker, int sphere) {
  const auto& spheres = scene.marker.spheres;
  if (sphere < 0 || sphere >= static_cast<int>(spheres.size()))
    throw std::invalid_argument("occluding_plate: the marker has no sphere " + std::to_string(sphere));
  constexpr double kInFrontMm = 30, kSideDiameters = 2.5;
  const Eigen::Vector3d centre = T_cam_marker.apply(spheres[sphere].center_marker_mm);
  const Eigen::Vector3d away = centre.normalized();  // from the left camera through the sphere's centre
  Transform T_cam_plate;
  T_cam_plate.rotation = canonical(Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), away));
  T_cam_plate.translation_mm = centre - kInFrontMm * away;
  const double side = kSideDiameters * spheres[sphere].diameter_mm;
  return {{T_cam_plate, side, side, kPlateAlbedo}};
}

}  // namespace dualeye::sim
