#include "host/sim/condition_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "host/sim/scene.hpp"

namespace dualeye::sim {

namespace {

// Both sweeps change between 0.7 s (the GA has long acquired) and 2.2 s, then hold.
double sweep_progress(double t_s) {
  constexpr double kStart_s = 0.7, kDuration_s = 1.5;
  return std::clamp((t_s - kStart_s) / kDuration_s, 0.0, 1.0);
}

}  // namespace

Lighting dimming_sweep(double t_s, const Lighting& base) {
  constexpr double kDarkest = 0.08;
  const double dim = sweep_progress(t_s);
  const double scale = std::pow(kDarkest, dim);
  Lighting l = base;
  l.lamp_intensity = base.lamp_intensity * scale;
  l.ambient = base.ambient * scale;
  return l;
}

Lighting sine_sweep(double t_s, const Lighting& base) {
  const double phase = 0.5 + 0.5 * std::sin(2 * std::numbers::pi * t_s / 3.0);
  Lighting l = base;
  l.lamp_intensity = 0.15 + 1.45 * phase;
  l.ambient = 0.05 + 0.45 * (1 - phase);
  return l;
}

Water silt_plume(double t_s, const Water& base) {
  constexpr double kMurk = 2.5, kVeilGain = 1.25;
  const double m = sweep_progress(t_s);
  const Water turbid = turbid_water();
  Water w = base;
  w.attenuation_per_m = base.attenuation_per_m * (1 - m) + kMurk * turbid.attenuation_per_m * m;
  w.veil_bgr = base.veil_bgr * (1 - m) + kVeilGain * turbid.veil_bgr * m;
  w.noise_sigma = base.noise_sigma * (1 - m) + turbid.noise_sigma * m;
  return w;
}

}  // namespace dualeye::sim
