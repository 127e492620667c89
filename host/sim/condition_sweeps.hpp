// Lighting and water that change during a run, for the robustness benchmark, the adaptation tests and the docs'
// figure: the same functions in all three, so the docs show the runs the tests check.
#pragma once

#include "host/sim/scene.hpp"

namespace dualeye::sim {

// The lamp dims from `base` to 8 % of it (and the ambient with it) between 0.7 s and 2.2 s, log-linearly, then
// stays dark: past about 1.8 s the spheres' limbs fall under the marker's value floor and fixed ranges lose it.
Lighting dimming_sweep(double t_s, const Lighting& base);

// A 3 s sine: lamp 0.15..1.6 against ambient 0.5..0.05 (daylight in and out while the lamp swings).
Lighting sine_sweep(double t_s, const Lighting& base);

// A silt plume: from `base` (clear pool water) the attenuation rises to 2.5x turbid_water()'s, the veil to a
// brighter grey and the noise to turbid's, between 0.7 s and 2.2 s, linearly, then stays. Fixed ranges lose the
// marker past about 2 s (the veil washes the spheres' saturation and hue out of the classes).
Water silt_plume(double t_s, const Water& base);

}  // namespace dualeye::sim
