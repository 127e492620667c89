#include "engine/refine/smooth_fitness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace dualeye {
namespace {

// Class pixels of a row left of x, with pixel c standing for the cell [c - 0.5, c + 0.5): the prefix sum
// interpolated linearly at x + 0.5, so the cell holding x counts with the fraction of it left of x. A span's
// coverage is the difference at its ends. Clamped to the row (cells outside hold no class pixels), which also
// keeps far-off circles from overflowing the integer conversion.
double covered_left_of(const std::int32_t* prefix, int width, double x) {
  const double u = std::clamp(x + 0.5, 0.0, static_cast<double>(width));
  const int c = std::min(static_cast<int>(u), width - 1);
  return prefix[c] + (u - c) * (prefix[c + 1] - prefix[c]);
}

}  // namespace

namespace {

// A class's pixels as a coverage source: 1 per class pixel.
struct ClassCoverage {
  const SegmentedImage& image;
  int class_index;
  double left_of(int row, double x) const {
    return covered_left_of(image.prefix_row(class_index, row), image.width(), x);
  }
};

template <class Coverage>
double disk_score(const Coverage& coverage, int width, int height, const Circle& circle, double ring_scale) {
  const double cx = circle.cx_px, cy = circle.cy_px, r = circle.r_px;
  if (!(r > 0) || !std::isfinite(cx) || !std::isfinite(cy) || width <= 0) return 0.0;
  const double r_outer = std::max(r, std::abs(ring_scale) * r);
  const double r2 = r * r, r_outer2 = r_outer * r_outer;
  // Rows outside the image add nothing (the normaliser is the area, not a row sum), so only the image's are read.
  const int first = static_cast<int>(std::max(0.0, std::ceil(cy - r_outer)));
  const int last = static_cast<int>(std::min(height - 1.0, std::floor(cy + r_outer)));
  // disk - ring = 2 disk - outer: the ring is the outer chord less the disk's.
  double sum = 0;
  for (int row = first; row <= last; ++row) {
    const double dy2 = (row - cy) * (row - cy);
    if (dy2 >= r_outer2) continue;
    if (dy2 < r2) {
      const double w = std::sqrt(r2 - dy2);
      sum += 2 * (coverage.left_of(row, cx + w) - coverage.left_of(row, cx - w));
    }
    const double w_outer = std::sqrt(r_outer2 - dy2);
    sum -= coverage.left_of(row, cx + w_outer) - coverage.left_of(row, cx - w_outer);
  }
  return sum / (std::numbers::pi * r2);
}

}  // namespace

double smooth_sphere_score(const SegmentedImage& image, int class_index, const Circle& circle, double ring_scale) {
  return disk_score(ClassCoverage{image, class_index}, image.width(), image.height(), circle, ring_scale);
}

double smooth_sphere_score(const EdgeCoverage& coverage, const SegmentedImage& image, const Circle& circle,
                           double ring_scale) {
  return disk_score(coverage, image.width(), image.height(), circle, ring_scale);
}

SmoothFitness::SmoothFitness(const StereoModel& stereo, const Marker& marker, const SegmentedImage& left,
                             const SegmentedImage& right, double ring_scale, const EdgeCoverages* edges)
    : stereo_(stereo),
      marker_(marker),
      images_{&left, &right},
      ring_scale_(ring_scale),
      edges_(edges) {}

double SmoothFitness::evaluate(const Transform& T_cam_marker, SphereScores* scores,
                               const SilhouetteScale& scale) const {
  const MarkerSilhouettes silhouettes = project_marker(stereo_, marker_, T_cam_marker);
  const std::size_t n = marker_.spheres.size();
  if (n == 0) return 0.0;
  double total = 0;
  for (int cam = 0; cam < 2; ++cam) {
    if (scores) (*scores)[cam].assign(n, 0.0);
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const SphereSilhouette& s = silhouettes[cam][i];
      if (!s.visible) continue;
      const Circle circle{s.circle.cx_px, s.circle.cy_px, s.circle.r_px * scale[cam]};
      const bool unmixed = edges_ && !(*edges_)[cam][i].empty();
      const double score =
          unmixed ? smooth_sphere_score((*edges_)[cam][i], *images_[cam], circle, ring_scale_)
                  : smooth_sphere_score(*images_[cam], marker_.spheres[i].class_index, circle, ring_scale_);
      if (scores) (*scores)[cam][i] = score;
      sum += score;
    }
    total += sum / static_cast<double>(n);
  }
  return total / 2.0;
}

}  // namespace dualeye
