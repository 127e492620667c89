// Lighting that changes during a run, for the robustness benchmark, the adaptation test and its figure: the
// same functions in all three, so the docs' plot shows the run the test checks.
#pragma once

#include "host/sim/scene.hpp"

namespace dualeye::sim {

// The lamp dims from `base` to 8 % of it (and the ambient with it) between 0.7 s and 2.2 s, log-linearly, then
// stays dark: past about 1.8 s the spheres' limbs fall under the marker's value floor and fixed ranges lose it.
Lighting dimming_sweep(double t_s, const Lighting& base);

// A 3 s sine: lamp 0.15..1.6 against ambient 0.5..0.05 (daylight in and out while the lamp swings).
Lighting sine_sweep(double t_s, const Lighting& base);

}  // namespace dualeye::sim
