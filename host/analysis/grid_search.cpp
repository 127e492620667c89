#include "host/analysis/grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dualeye::analysis {
namespace {

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

int axis_index(const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (name == kAxisNames[i]) return i;
  throw std::invalid_argument("unknown axis '" + name + "' (x, y or z: translations in the left camera frame)");
}

}  // namespace

std::array<int, 2> parse_axes(const std::string& text) {
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) throw std::invalid_argument("needs two axes joined by a comma, as x,y");
  const std::array<int, 2> axes = {axis_index(text.substr(0, comma)), axis_index(text.substr(comma + 1))};
  if (axes[0] == axes[1]) throw std::invalid_argument("the two axes must differ");
  return axes;
}

const char* axis_name(int axis) { return kAxisNames.at(static_cast<std::size_t>(axis)); }

long points_per_axis(const GridSpec& spec) {
  if (!(spec.step_mm > 0) || !std::isfinite(spec.step_mm)) throw std::invalid_argument("step must be > 0");
  if (!(spec.range_mm > 0) || !std::isfinite(spec.range_mm)) throw std::invalid_argument("range must be > 0");
  const double half = std::floor(spec.range_mm / spec.step_mm * (1 + 1e-12));
  // Compared before the cast: a huge ratio would overflow long.
  if (half > static_cast<double>(kMaxGridPoints)) return kMaxGridPoints + 1;
  return 2 * static_cast<long>(half) + 1;
}

GridResult full_search(const PoseFitness& fitness, const Transform& centre, const GridSpec& spec,
                       const std::function<void(long, long)>& progress) {
  GridResult grid{spec, centre, points_per_axis(spec), {}, {}};
  const long n = grid.n;
  if (n > kMaxGridPoints / n)
    throw std::invalid_argument("the grid has " + std::to_string(n) + " x " + std::to_string(n) +
                                " points, more than " + std::to_string(kMaxGridPoints));
  const long total = n * n;
  grid.fitness.resize(static_cast<std::size_t>(total));
  std::vector<Transform> poses;
  for (long first = 0; first < total; first += kGridBatch) {
    const long count = std::min(kGridBatch, total - first);
    poses.assign(static_cast<std::size_t>(count), centre);
    for (long p = 0; p < count; ++p) {
      const long index = first + p;
      Eigen::Vector3d& t = poses[static_cast<std::size_t>(p)].translation_mm;
      t[spec.axes[0]] = grid.value_mm(0, index % n);
      t[spec.axes[1]] = grid.value_mm(1, index / n);
    }
    fitness(poses, std::span<double>(grid.fitness).subspan(static_cast<std::size_t>(first),
                                                             static_cast<std::size_t>(count)));
    if (progress) progress(first + count, total);
  }
  const long best = std::max_element(grid.fitness.begin(), grid.fitness.end()) - grid.fitness.begin();
  grid.best = {{grid.value_mm(0, best % n), grid.value_mm(1, best / n)}, grid.fitness[static_cast<std::size_t>(best)]};
  return grid;
}

GridPoint on_axes(const GridSpec& spec, const Transform& T_cam_marker, double fitness) {
  return {{T_cam_marker.translation_mm[spec.axes[0]], T_cam_marker.translation_mm[spec.axes[1]]}, fitness};
}

double distance_mm(const GridPoint& a, const GridPoint& b) { return std::hypot(a.mm[0] - b.mm[0], a.mm[1] - b.mm[1]); }

}  // namespace dualeye::analysis
