#include "host/analysis/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace dualeye::analysis {
namespace {

constexpr std::array<const char*, 6> kAxisNames = {"x", "y", "z", "rx", "ry", "rz"};
constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

int axis_index(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kAxisNames[i]) return i;
  throw std::invalid_argument("unknown axis '" + name +
                              "' (x, y, z: mm along, rx, ry, rz: degrees about the left camera's axes)");
}

// The centre's own value on an axis: its translation, or 0 for a turn.
double origin(const Transform& centre, int axis) { return is_rotation(axis) ? 0.0 : centre.translation_mm[axis]; }

void move(Transform& pose, int axis, double value) {
  if (!is_rotation(axis)) {
    pose.translation_mm[axis] = value;
    return;
  }
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(value * kRadPerDeg, Eigen::Vector3d::Unit(axis - 3)));
  pose.rotation = canonical(turn * pose.rotation);
}

}  // namespace

const char* axis_name(int axis) { return kAxisNames.at(static_cast<std::size_t>(axis)); }
const char* axis_unit(int axis) { return is_rotation(axis) ? "deg" : "mm"; }

std::array<int, 2> parse_axes(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw std::invalid_argument("needs two axes joined by a comma, as x,y");
  const std::array<int, 2> axes = {axis_index(text.substr(0, comma)), axis_index(text.substr(comma + 1))};
  if (axes[0] == axes[1]) throw std::invalid_argument("the two axes must differ");
  return axes;
}

long points_per_axis(const GridSpec& spec, int slot) {
  const double step = spec.step(slot), range = spec.range(slot);
  if (!(step > 0) || !std::isfinite(step)) throw std::invalid_argument("step must be > 0");
  if (!(range > 0) || !std::isfinite(range)) throw std::invalid_argument("range must be > 0");
  const double half = std::floor(range / step * (1 + 1e-12));
  // Compared before the cast: a huge ratio would overflow long.
  if (half > static_cast<double>(kMaxGridPoints)) return kMaxGridPoints + 1;
  return 2 * static_cast<long>(half) + 1;
}

double GridResult::value(int slot, long k) const {
  return origin(centre, spec.axes[slot]) + (k - n[slot] / 2) * spec.step(slot);
}

GridResult full_search(const PoseFitness& fitness, const Transform& centre, const GridSpec& spec,
                       const std::function<void(long, long)>& progress) {
  GridResult grid{spec, centre, {points_per_axis(spec, 0), points_per_axis(spec, 1)}, {}, {}};
  const long n0 = grid.n[0];
  if (grid.n[1] > kMaxGridPoints / n0)
    throw std::invalid_argument("the grid has " + std::to_string(n0) + " x " + std::to_string(grid.n[1]) +
                                " points, more than " + std::to_string(kMaxGridPoints));
  const long total = n0 * grid.n[1];
  grid.fitness.resize(static_cast<std::size_t>(total));
  std::vector<Transform> poses;
  for (long first = 0; first < total; first += kGridBatch) {
    const long count = std::min(kGridBatch, total - first);
    poses.assign(static_cast<std::size_t>(count), centre);
    for (long p = 0; p < count; ++p) {
      Transform& pose = poses[static_cast<std::size_t>(p)];
      move(pose, spec.axes[0], grid.value(0, (first + p) % n0));
      move(pose, spec.axes[1], grid.value(1, (first + p) / n0));
    }
    fitness(poses, std::span<double>(grid.fitness).subspan(static_cast<std::size_t>(first),
                                                             static_cast<std::size_t>(count)));
    if (progress) progress(first + count, total);
  }
  const long best = std::max_element(grid.fitness.begin(), grid.fitness.end()) - grid.fitness.begin();
  grid.best = {{grid.value(0, best % n0), grid.value(1, best / n0)}, grid.fitness[static_cast<std::size_t>(best)]};
  return grid;
}

GridPoint on_axes(const GridSpec& spec, const Transform& centre, const Transform& T_cam_marker, double fitness) {
  GridPoint point{{}, fitness};
  // The turn from the centre's rotation as a rotation vector; its component along an axis is the turn about it.
  const Eigen::AngleAxisd turn(canonical(T_cam_marker.rotation * centre.rotation.conjugate()));
  const Eigen::Vector3d turn_deg = turn.axis() * turn.angle() / kRadPerDeg;
  for (int slot = 0; slot < 2; ++slot) {
    const int axis = spec.axes[slot];
    point.value[slot] = is_rotation(axis) ? turn_deg[axis - 3] : T_cam_marker.translation_mm[axis];
  }
  return point;
}

std::string gap_text(const GridSpec& spec, const GridPoint& a, const GridPoint& b, GapStyle style) {
  const bool key_value = style == GapStyle::key_value;
  char text[64];
  if (is_rotation(spec.axes[0]) == is_rotation(spec.axes[1])) {
    const double distance = std::hypot(a.value[0] - b.value[0], a.value[1] - b.value[1]);
    const char* unit = axis_unit(spec.axes[0]);
    if (key_value) std::snprintf(text, sizeof text, "distance_%s=%.3f", unit, distance);
    else std::snprintf(text, sizeof text, "%.3f %s", distance, unit);
    return text;
  }
  const auto difference = [&](int slot) {
    const int axis = spec.axes[slot];
    const double gap = std::abs(a.value[slot] - b.value[slot]);
    if (key_value) std::snprintf(text, sizeof text, "difference_%s_%s=%.3f", axis_name(axis), axis_unit(axis), gap);
    else std::snprintf(text, sizeof text, "%s %.3f %s", axis_name(axis), gap, axis_unit(axis));
    return std::string(text);
  };
  return difference(0) + (key_value ? " " : ", ") + difference(1);
}

}  // namespace dualeye::analysis
