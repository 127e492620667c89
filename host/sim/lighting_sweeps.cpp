#include "host/sim/lighting_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dualeye::sim {

Lighting dimming_sweep(double t_s, const Lighting& base) {
  constexpr double kStart_s = 0.7, kDuration_s = 1.5, kDarkest = 0.08;
  const double dim = std::clamp((t_s - kStart_s) / kDuration_s, 0.0, 1.0);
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

}  // namespace dualeye::sim
