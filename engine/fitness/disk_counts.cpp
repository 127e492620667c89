#include "engine/fitness/disk_counts.hpp"

#include <algorithm>
#include <cmath>

namespace dualeye {
namespace {

// Beyond this no circle can be iterated row by row in reasonable time, and none can match pixels of a real
// image either (its score tends to 0), so such circles are scored as unseen.
constexpr double kMaxCoordinatePx = 1e7;

struct Span {
  std::int64_t lo = 0, hi = -1;  // inclusive; empty when lo > hi
  std::int64_t size() const { return std::max<std::int64_t>(0, hi - lo + 1); }
};

// The columns of one row with (col - cx)^2 + dy^2 <= r2. sqrt and ceil/floor may land one lattice point off
// at the span ends, so the ends are settled with the defining predicate itself (the disk is convex in col).
Span row_span(double cx, double dy, double r2) {
  const double dy2 = dy * dy;
  if (dy2 > r2) return {};
  const auto inside = [&](std::int64_t col) {
    const double dx = static_cast<double>(col) - cx;
    return dx * dx + dy2 <= r2;
  };
  const double w = std::sqrt(r2 - dy2);
  Span s{static_cast<std::int64_t>(std::ceil(cx - w)), static_cast<std::int64_t>(std::floor(cx + w))};
  while (inside(s.lo - 1)) --s.lo;
  while (s.lo <= s.hi && !inside(s.lo)) ++s.lo;
  while (inside(s.hi + 1)) ++s.hi;
  while (s.hi >= s.lo && !inside(s.hi)) --s.hi;
  return s;
}

std::int32_t clipped_count(const SegmentedImage& image, int k, int row, const Span& s) {
  if (s.lo > s.hi) return 0;
  const std::int64_t lo = std::max<std::int64_t>(s.lo, 0), hi = std::min<std::int64_t>(s.hi, image.width() - 1);
  return image.row_count(k, row, static_cast<int>(lo), static_cast<int>(hi));
}

}  // namespace

DiskCounts count_disk(const SegmentedImage& image, int class_index, const Circle& circle, double ring_scale) {
  DiskCounts counts;
  const double cx = circle.cx_px, cy = circle.cy_px, r = circle.r_px;
  const double r_outer = std::max(r, std::abs(ring_scale) * r);
  if (!(r >= 0) || !(std::abs(cx) + r_outer < kMaxCoordinatePx) || !(std::abs(cy) + r_outer < kMaxCoordinatePx)) {
    return counts;
  }
  const double r2 = r * r, r_outer2 = (ring_scale * r) * (ring_scale * r);

  // The whole disk's rows, for its area; class counts only where the row is in the image. The row range has a
  // row of slack each side so that rounding in cy +- r never drops a row the predicate accepts.
  const auto disk_last = static_cast<std::int64_t>(std::ceil(cy + r)) + 1;
  for (auto row = static_cast<std::int64_t>(std::floor(cy - r)) - 1; row <= disk_last; ++row) {
    const Span s = row_span(cx, static_cast<double>(row) - cy, r2);
    counts.inside_area += s.size();
    if (row >= 0 && row < image.height()) {
      counts.inside_class += clipped_count(image, class_index, static_cast<int>(row), s);
    }
  }
  if (r_outer2 <= r2) return counts;  // |ring_scale| <= 1: no ring

  // The ring only matters inside the image; the inner span of a row lies within its outer span.
  const auto first = std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor(cy - r_outer)) - 1);
  const auto last = std::min<std::int64_t>(image.height() - 1, static_cast<std::int64_t>(std::ceil(cy + r_outer)) + 1);
  for (std::int64_t row = first; row <= last; ++row) {
    const double dy = static_cast<double>(row) - cy;
    const int k = class_index, row_i = static_cast<int>(row);
    counts.ring_class += clipped_count(image, k, row_i, row_span(cx, dy, r_outer2)) -
                         clipped_count(image, k, row_i, row_span(cx, dy, r2));
  }
  return counts;
}

double sphere_score(const DiskCounts& counts) {
  if (counts.inside_area == 0) return 0.0;
  return static_cast<double>(counts.inside_class - counts.ring_class) / static_cast<double>(counts.inside_area);
}

}  // namespace dualeye
