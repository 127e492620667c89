// The papers' "full search": the fitness on a regular grid over two pose axes around a pose (the GA's best),
// the other axes held at that pose, to check that the GA found the peak. The fitness is a callable, so the
// search sees whatever scores the GA (Tracker::evaluate).
//
// Axes, all in the left camera frame: x, y, z move the marker along the camera's axes (mm); rx, ry, rz turn
// it about the camera's x, y, z axes through the marker's origin, left in place (degrees from the GA's
// rotation, so 0 is the GA's best).
#pragma once

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "dualeye/pose.hpp"

namespace dualeye::analysis {

using PoseFitness = std::function<void(std::span<const Transform> T_cam_marker, std::span<double> fitness)>;

inline constexpr long kMaxGridPoints = 4'000'000;  // ~1.5 s of SIMD fitness on two cores; more is a typo
inline constexpr long kGridBatch = 65'536;         // poses per fitness call: a progress line between calls

// 0..2: x, y, z; 3..5: rx, ry, rz.
inline bool is_rotation(int axis) { return axis >= 3; }
const char* axis_name(int axis);
const char* axis_unit(int axis);  // "mm" or "deg"
// "x,y" -> {0, 1}; "x,rz" -> {0, 5}. Throws std::invalid_argument saying what is wrong (unknown name, the
// same axis twice).
std::array<int, 2> parse_axes(const std::string& text);

struct GridSpec {
  std::array<int, 2> axes{0, 1};  // across, then up the figure
  double range_mm = 20, step_mm = 1;     // translation axes span their value -range .. +range
  double range_deg = 10, step_deg = 0.5;  // rotation axes likewise, around 0
  double range(int slot) const { return is_rotation(axes[slot]) ? range_deg : range_mm; }
  double step(int slot) const { return is_rotation(axes[slot]) ? step_deg : step_mm; }
};

// Points along axis slot 0 or 1: 2 * floor(range / step) + 1, the centre one of them (kMaxGridPoints + 1 when
// it would be more). Throws std::invalid_argument when the range or step is not a positive finite number.
long points_per_axis(const GridSpec& spec, int slot);

struct GridPoint {
  std::array<double, 2> value{};  // the two axes' values, in their units
  double fitness = 0;
};

struct GridResult {
  GridSpec spec;
  Transform centre;
  std::array<long, 2> n{};      // points per axis
  std::vector<double> fitness;  // fitness[j * n[0] + i]: i along axes[0], j along axes[1], both increasing
  GridPoint best;               // the highest fitness; on a tie the first in that order

  double value(int slot, long k) const;  // axis slot 0 or 1, index k in 0..n[slot]-1
};

// Throws std::invalid_argument as points_per_axis does, and when the grid has more than kMaxGridPoints.
// `progress` (optional) is told the points done after each batch.
GridResult full_search(const PoseFitness& fitness, const Transform& centre, const GridSpec& spec,
                       const std::function<void(long done, long total)>& progress = {});

// Where a pose lies on the grid's two axes; a rotation axis reads the turn from the centre's rotation about it.
GridPoint on_axes(const GridSpec& spec, const Transform& centre, const Transform& T_cam_marker, double fitness);
// How far b lies from a: the distance on the axes when both have one unit, else each axis's difference. prose,
// for the heat map's title: "0.420 mm", "x 0.200 mm, rz 0.500 deg"; key_value, for fullsearch's stdout:
// "distance_mm=0.420", "difference_x_mm=0.200 difference_rz_deg=0.500".
enum class GapStyle { prose, key_value };
std::string gap_text(const GridSpec& spec, const GridPoint& a, const GridPoint& b, GapStyle style);

}  // namespace dualeye::analysis
