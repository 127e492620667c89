#include "engine/stats/quantile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace dualeye::stats {

double quantile(std::vector<double> samples, double q) {
  if (!(q >= 0 && q <= 1)) throw std::invalid_argument("quantile: q must be in [0, 1], got " + std::to_string(q));
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  if (samples.empty() || std::any_of(samples.begin(), samples.end(), [](double x) { return std::isnan(x); })) {
    return kNaN;
  }
  const double h = q * static_cast<double>(samples.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(h));
  const auto below = samples.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(samples.begin(), below, samples.end());
  const double fraction = h - static_cast<double>(k);
  if (fraction == 0) return *below;
  const double above = *std::min_element(below + 1, samples.end());
  // Equal neighbours are returned as they are: inf - inf would make an infinite pair's quantile NaN.
  if (above == *below) return above;
  return *below + fraction * (above - *below);
}

double median(std::vector<double> samples) { return quantile(std::move(samples), 0.5); }

}  // namespace dualeye::stats
