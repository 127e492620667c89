// The papers' "full search": the fitness on a regular grid over two translation axes of the left camera frame
// around a pose (the GA's best), the other axes and the rotation held at that pose, to check that the GA found
// the peak. The fitness is a callable, so the search sees whatever scores the GA (Tracker::evaluate).
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"

namespace dualeye::analysis {

using PoseFitness = std::function<void(std::span<const Transform> T_cam_marker, std::span<double> fitness)>;

inline constexpr long kMaxGridPoints = 4'000'000;  // ~2 s of SIMD fitness on two cores; more is a typo
inline constexpr long kGridBatch = 65'536;         // poses per fitness call: a progress line between calls

struct GridSpec {
  std::array<int, 2> axes{0, 1};  // cam-frame translation axes (0 x, 1 y, 2 z): across, then up the figure
  double range_mm = 20;           // each axis spans centre -range .. centre +range
  double step_mm = 1;
};

// "x,y" -> {0, 1}. Throws std::invalid_argument saying what is wrong (unknown name, the same axis twice).
std::array<int, 2> parse_axes(const std::string& text);
const char* axis_name(int axis);  // "x", "y", "z"

// Points per axis: 2 * floor(range / step) + 1, the centre one of them. Throws std::invalid_argument naming
// range or step when one is not a positive finite number.
long points_per_axis(const GridSpec& spec);

struct GridPoint {
  std::array<double, 2> mm{};  // the two axes' values, cam frame
  double fitness = 0;
};

struct GridResult {
  GridSpec spec;
  Transform centre;
  long n = 0;                   // points per axis
  std::vector<double> fitness;  // fitness[j * n + i]: i along axes[0], j along axes[1], both increasing
  GridPoint best;               // the highest fitness; on a tie the first in that order

  double value_mm(int slot, long k) const {  // axis slot 0 or 1, index k in 0..n-1
    return centre.translation_mm[spec.axes[slot]] + (k - n / 2) * spec.step_mm;
  }
};

// Throws std::invalid_argument as points_per_axis does, and when n * n > kMaxGridPoints. `progress` (optional)
// is told the points done after each batch.
GridResult full_search(const PoseFitness& fitness, const Transform& centre, const GridSpec& spec,
                       const std::function<void(long done, long total)>& progress = {});

// The point of a pose on the grid's two axes.
GridPoint on_axes(const GridSpec& spec, const Transform& T_cam_marker, double fitness);
// Distance in mm on the two axes.
double distance_mm(const GridPoint& a, const GridPoint& b);

}  // namespace dualeye::analysis
