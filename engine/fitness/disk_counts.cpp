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
  const bool has_ring = r_outer2 > r2;  // |ring_scale| <= 1: no ring

  // One pass over the rows of the whole ring (a row of slack each side, so rounding in cy +- r never drops a
  // row the predicate accepts). The disk's span of a row serves its area (unclipped: the perfect score), its
  // class count and the ring's inner edge; the outer span is only needed inside the image.
  const double reach = has_ring ? std::sqrt(r_outer2) : r;
  const auto last = static_cast<std::int64_t>(std::ceil(cy + reach)) + 1;
  for (auto row = static_cast<std::int64_t>(std::floor(cy - reach)) - 1; row <= last; ++row) {
    const double dy = static_cast<double>(row) - cy;
    const Span disk = row_span(cx, dy, r2);
    counts.inside_area += disk.size();
    if (row < 0 || row >= image.height()) continue;
    const int row_i = static_cast<int>(row);
    const std::int32_t inside = clipped_count(image, class_index, row_i, disk);
    counts.inside_class += inside;
    if (has_ring) counts.ring_class += clipped_count(image, class_index, row_i, row_span(cx, dy, r_outer2)) - inside;
  }
  return counts;
}

double sphere_score(const DiskCounts& counts) {
  if (counts.inside_area == 0) return 0.0;
  return static_cast<double>(counts.inside_class - counts.ring_class) / static_cast<double>(counts.inside_area);
}

}  // namespace dualeye
