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

std::int64_t clip_lo(const Span& s) { return std::max<std::int64_t>(s.lo, 0); }
std::int64_t clip_hi(const Span& s, int width) { return std::min<std::int64_t>(s.hi, width - 1); }

std::int32_t clipped_count(const SegmentedImage& image, int k, int row, const Span& s) {
  if (s.lo > s.hi) return 0;
  return image.row_count(k, row, static_cast<int>(clip_lo(s)), static_cast<int>(clip_hi(s, image.width())));
}

// Calls row_fn(row, disk span, outer span) for every row the ring can touch (a row of slack each side, so
// rounding in cy +- r never drops a row the predicate accepts); the outer span equals the disk's when there is
// no ring. Returns false, calling nothing, for a circle too far out to iterate (scored as unseen).
template <class RowFn>
bool visit_rows(const Circle& circle, double ring_scale, RowFn&& row_fn) {
  const double cx = circle.cx_px, cy = circle.cy_px, r = circle.r_px;
  const double r_outer = std::max(r, std::abs(ring_scale) * r);
  if (!(r >= 0) || !(std::abs(cx) + r_outer < kMaxCoordinatePx) || !(std::abs(cy) + r_outer < kMaxCoordinatePx)) {
    return false;
  }
  const double r2 = r * r, r_outer2 = (ring_scale * r) * (ring_scale * r);
  const bool has_ring = r_outer2 > r2;  // |ring_scale| <= 1: no ring
  const double reach = has_ring ? std::sqrt(r_outer2) : r;
  const auto last = static_cast<std::int64_t>(std::ceil(cy + reach)) + 1;
  for (auto row = static_cast<std::int64_t>(std::floor(cy - reach)) - 1; row <= last; ++row) {
    const double dy = static_cast<double>(row) - cy;
    const Span disk = row_span(cx, dy, r2);
    row_fn(row, disk, has_ring ? row_span(cx, dy, r_outer2) : disk);
  }
  return true;
}

}  // namespace

DiskCounts count_disk(const SegmentedImage& image, int class_index, const Circle& circle, double ring_scale) {
  // The disk's span of a row serves its area (unclipped: the perfect score), its class count and the ring's
  // inner edge; the outer span is only needed inside the image.
  DiskCounts counts;
  visit_rows(circle, ring_scale, [&](std::int64_t row, const Span& disk, const Span& outer) {
    counts.inside_area += disk.size();
    if (row < 0 || row >= image.height()) return;
    const int row_i = static_cast<int>(row);
    const std::int32_t inside = clipped_count(image, class_index, row_i, disk);
    counts.inside_class += inside;
    if (outer.lo != disk.lo || outer.hi != disk.hi) {
      counts.ring_class += clipped_count(image, class_index, row_i, outer) - inside;
    }
  });
  return counts;
}

std::uint32_t bounds_signature(const Circle& circle, double ring_scale, int width, int height) {
  std::uint32_t hash = kFnvOffset;
  visit_rows(circle, ring_scale, [&](std::int64_t row, const Span& disk, const Span& outer) {
    if (row < 0 || row >= height || clip_lo(outer) > clip_hi(outer, width)) return;
    const bool disk_empty = clip_lo(disk) > clip_hi(disk, width);
    const std::int64_t values[5] = {row, disk_empty ? 0 : clip_lo(disk), disk_empty ? -1 : clip_hi(disk, width),
                                    clip_lo(outer), clip_hi(outer, width)};
    for (std::int64_t v : values) hash = fnv1a(hash, static_cast<std::int32_t>(v));
  });
  return hash;
}

double sphere_score(const DiskCounts& counts) {
  if (counts.inside_area == 0) return 0.0;
  return static_cast<double>(counts.inside_class - counts.ring_class) / static_cast<double>(counts.inside_area);
}

}  // namespace dualeye
