#include "engine/control/thrust_linearisation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dualeye {

double linear_volts(double thrust_n, const ThrusterSpec& spec) {
  const double full = thrust_n >= 0 ? spec.max_thrust_n : spec.max_reverse_thrust_n;
  return std::clamp(kNeutralVolts - kNeutralVolts * thrust_n / full, 0.0, kMaxVolts);
}

double linear_thrust(double volts, const ThrusterSpec& spec) {
  const double v = std::clamp(volts, 0.0, kMaxVolts);
  return (kNeutralVolts - v) / kNeutralVolts * (v <= kNeutralVolts ? spec.max_thrust_n : spec.max_reverse_thrust_n);
}

ThrustLinearisation::ThrustLinearisation(const ThrustCurve& curve, const std::string& thruster_name)
    : volts_(curve.volts), thrust_(curve.thrust_n) {
  const std::string who = "thrust curve of '" + thruster_name + "': ";
  if (volts_.size() != thrust_.size()) throw std::invalid_argument(who + "volts and thrust_n differ in size");
  if (volts_.size() < 2) throw std::invalid_argument(who + "needs at least 2 points");
  for (std::size_t i = 0; i < volts_.size(); ++i) {
    if (!std::isfinite(volts_[i]) || !std::isfinite(thrust_[i]))
      throw std::invalid_argument(who + "values must be finite");
    if (i == 0) continue;
    if (volts_[i] <= volts_[i - 1]) throw std::invalid_argument(who + "volts must be strictly increasing");
    // A curve that turns back up has two voltages for one thrust; the inversion would pick one at random.
    if (thrust_[i] > thrust_[i - 1]) throw std::invalid_argument(who + "thrust_n must not increase with volts");
  }
}

double ThrustLinearisation::volts(double thrust_n) const {
  if (thrust_n == 0) return kNeutralVolts;
  const std::size_t n = volts_.size();
  // thrust is non-increasing, so {v : thrust(v) >= T > 0} is an interval starting at the curve's first point;
  // its upper end is where the segment crosses T (and mirrored for T < 0).
  double v = 0;
  if (thrust_n > 0) {
    v = volts_.front();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (thrust_[i] >= thrust_n && thrust_n > thrust_[i + 1]) {
        const double f = (thrust_n - thrust_[i]) / (thrust_[i + 1] - thrust_[i]);
        v = volts_[i] + f * (volts_[i + 1] - volts_[i]);
        break;
      }
      if (thrust_[i + 1] >= thrust_n) v = volts_[i + 1];
    }
  } else {
    v = volts_.back();
    for (std::size_t i = n - 1; i > 0; --i) {
      if (thrust_[i] <= thrust_n && thrust_n < thrust_[i - 1]) {
        const double f = (thrust_n - thrust_[i]) / (thrust_[i - 1] - thrust_[i]);
        v = volts_[i] + f * (volts_[i - 1] - volts_[i]);
        break;
      }
      if (thrust_[i - 1] <= thrust_n) v = volts_[i - 1];
    }
  }
  return std::clamp(v, 0.0, kMaxVolts);
}

}  // namespace dualeye
