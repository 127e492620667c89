// Desired thrust -> command voltage, per thruster (papers' eq. 1 sign: below 2.5 V pushes along +direction).
#pragma once

#include <string>
#include <vector>

#include "dualeye/control.hpp"

namespace dualeye {

// Without a measured curve: thrust proportional to the distance from 2.5 V, full thrust at 0 V, full reverse
// at 5 V; clamped to 0..5 V.
double linear_volts(double thrust_n, const ThrusterSpec& spec);
// Its inverse on 0..5 V: the thrust that linear_volts maps to `volts`.
double linear_thrust(double volts, const ThrusterSpec& spec);

// The papers' dead-band removal (4.2.1): the measured curve inverted, so that any non-zero thrust request
// jumps straight over the dead band instead of being swallowed by it.
class ThrustLinearisation {
 public:
  // Throws std::invalid_argument naming the thruster unless the curve has >= 2 finite points, equal sizes,
  // strictly increasing volts and non-increasing thrust.
  ThrustLinearisation(const ThrustCurve& curve, const std::string& thruster_name);

  // The voltage that produces thrust_n by linear interpolation of the curve. 0 N -> exactly 2.5 V. A positive
  // request gets the largest voltage whose thrust reaches it (just below the dead band's lower edge for a tiny
  // request), a negative one the smallest; a request beyond the curve gets its end voltage.
  double volts(double thrust_n) const;

 private:
  std::vector<double> volts_, thrust_;
};

}  // namespace dualeye
