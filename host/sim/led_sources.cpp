#include "host/sim/led_sources.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dualeye::sim {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;
// Water's refractive index against air: total reflection beyond asin(1 / 1.333) = 48.6 deg from the vertical.
constexpr double kWaterIndex = 1.333;

// A disc of diameter_mm whose centre is at p_mm (its image, for a reflection) along a water path of path_mm, of
// radiance `radiance_bgr` before the water: its radiance at the sensor and the glow the lens and the water
// spread round it, that glow's flux the disc's flux times their shares, falling off exponentially past the edge.
SeenLight seen_disc(const LedScene& scene, SeenLight::Kind kind, int index, const Eigen::Vector3d& p_mm, double path_mm,
                    double diameter_mm, const Eigen::Vector3d& radiance_bgr) {
  SeenLight light;
  light.kind = kind;
  light.index = index;
  light.direction_cam = p_mm.normalized();
  light.path_mm = path_mm;
  light.radius_rad = std::atan(diameter_mm / 2 / p_mm.norm());
  const double path_m = path_mm / 1000;
  light.disc_bgr = radiance_bgr.cwiseProduct((-scene.water.attenuation_per_m * path_m).array().exp().matrix());
  const double radius_px = light.radius_rad * scene.camera.fx_px;
  light.glow_width_px = scene.sensor.lens_glow_width_px + scene.water.glow_widening_px_per_m * path_m;
  const double share = scene.sensor.lens_glow_share + 1 - std::exp(-scene.water.forward_scatter_per_m * path_m);
  // The glow A exp(-(r - R) / w) past the disc's edge R integrates to A 2 pi (w R + w^2) over the image.
  const double w = light.glow_width_px;
  light.glow_bgr =
      light.disc_bgr * (std::numbers::pi * radius_px * radius_px * share / (kTwoPi * (w * radius_px + w * w)));
  return light;
}

Eigen::Vector3d led_radiance(const LedScene& scene, const led::Led& led, double emission) {
  const int colour = static_cast<int>(led.colour);
  return scene.look.response_bgr[colour] * (scene.look.radiance[colour] * emission);
}

// The ripples move a mirror image by twice the surface's slope times the image's distance behind the surface
// (as a fraction of its whole path), and stretch it; each light's own phase, as the waves pass each spot at its own
// time.
void add_ripple(const WaterSurface& surface, double time_s, int index, double behind_share, SeenLight& light) {
  const double phase = kTwoPi * time_s / surface.ripple_period_s + 1.7 * index;
  const double tilt_v = 2 * surface.ripple_slope_rad * std::sin(phase) * behind_share;
  const double tilt_h = surface.ripple_slope_rad * std::sin(1.37 * phase + 2.9) * behind_share;
  const Eigen::Vector3d v = image_up(light.direction_cam);
  const Eigen::Vector3d h = light.direction_cam.cross(v);
  light.direction_cam = (light.direction_cam + tilt_v * v + tilt_h * h).normalized();
  light.stretch = 1 + surface.ripple_stretch * (0.5 + 0.5 * std::sin(0.77 * phase + 1.1));
  light.disc_bgr /= light.stretch;
  light.glow_bgr /= light.stretch;
}

void add_reflection(const LedScene& scene, const LedView& view, int index, const Eigen::Vector3d& p_cam,
                    std::vector<SeenLight>& lights) {
  const double h = scene.surface.height_mm;
  if (!totally_reflected(p_cam, h)) return;
  const Eigen::Vector3d image = mirrored_across_surface(p_cam, h);
  const Eigen::Vector3d on_surface = image * (h / -image.y());
  const double emission = led_emission(view.T_cam_marker, (on_surface - p_cam).normalized());
  if (emission <= 0) return;
  const led::Led& led = scene.marker.leds[index];
  SeenLight light = seen_disc(scene, SeenLight::Kind::reflection, index, image, image.norm(), led.diameter_mm,
                              led_radiance(scene, led, emission) * scene.surface.image_share);
  add_ripple(scene.surface, view.time_s, index, (p_cam - on_surface).norm() / image.norm(), light);
  lights.push_back(light);
}

}  // namespace

Eigen::Vector3d image_up(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d up(0, -1, 0);
  return (up - up.dot(direction) * direction).normalized();
}

Eigen::Vector3d mirrored_across_surface(const Eigen::Vector3d& p_cam_mm, double height_mm) {
  return {p_cam_mm.x(), -2 * height_mm - p_cam_mm.y(), p_cam_mm.z()};
}

bool totally_reflected(const Eigen::Vector3d& p_cam_mm, double height_mm) {
  if (p_cam_mm.y() <= -height_mm) return false;  // at or above the surface
  const Eigen::Vector3d image = mirrored_across_surface(p_cam_mm, height_mm);
  // The ray to the mirror image crosses the surface at the angle it makes with the vertical.
  const double sin_incidence = std::hypot(image.x(), image.z()) / image.norm();
  return sin_incidence > 1 / kWaterIndex;
}

double led_emission(const Transform& T_cam_marker, const Eigen::Vector3d& toward_cam) {
  const Eigen::Vector3d axis = T_cam_marker.rotation * Eigen::Vector3d(0, 0, -1);
  return std::max(0.0, axis.dot(toward_cam));
}

std::vector<SeenLight> seen_lights(const LedScene& scene, const LedView& view) {
  std::vector<SeenLight> lights;
  if (view.lights_on)
    for (int i = 0; i < static_cast<int>(scene.marker.leds.size()); ++i) {
      const led::Led& led = scene.marker.leds[i];
      const Eigen::Vector3d p = view.T_cam_marker.apply(led.position_mm);
      if (p.z() <= 0) continue;
      const double emission = led_emission(view.T_cam_marker, -p.normalized());
      if (emission > 0)
        lights.push_back(seen_disc(scene, SeenLight::Kind::marker, i, p, p.norm(), led.diameter_mm,
                                   led_radiance(scene, led, emission)));
      if (scene.surface.present) add_reflection(scene, view, i, p, lights);
    }
  const Transform T = T_cam_world(view.camera_pan_deg);
  for (int i = 0; i < static_cast<int>(scene.distractors.size()); ++i) {
    const Distractor& d = scene.distractors[i];
    const Eigen::Vector3d p = T.apply(d.position_world_mm);
    if (p.z() > 0)
      lights.push_back(
          seen_disc(scene, SeenLight::Kind::distractor, i, p, p.norm(), d.diameter_mm, d.response_bgr * d.radiance));
  }
  // Reflections whose image lies behind the camera cannot be seen either.
  std::erase_if(lights, [](const SeenLight& l) { return l.direction_cam.z() <= 0; });
  return lights;
}

}  // namespace dualeye::sim
