// count_disk of one circle, rows in lanes: each row vector's disk and outer spans (row_spans-inl.h) are turned
// into the class table indices of their counts, queued and looked up scalar; unclipped disk areas are summed in
// lanes. Re-included once per Highway target through simd_kernels.cpp's foreach_target.
#if defined(DUALEYE_SIMD_CIRCLE_COUNT_INL_H_) == defined(HWY_TARGET_TOGGLE)  // NOLINT
#ifdef DUALEYE_SIMD_CIRCLE_COUNT_INL_H_
#undef DUALEYE_SIMD_CIRCLE_COUNT_INL_H_
#else
#define DUALEYE_SIMD_CIRCLE_COUNT_INL_H_
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "engine/fitness/backend.hpp"
#include "engine/fitness/simd/disk_parts-inl.h"
#include "engine/fitness/simd/lanes-inl.h"
#include "engine/fitness/simd/row_spans-inl.h"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace dualeye::simd::HWY_NAMESPACE {

// As disk_counts.cpp: circles reaching beyond this are scored as unseen.
constexpr double kMaxCoordinatePx = 1e7;
// Past this reach no span is certified: the float area lanes would no longer be exact integers.
constexpr double kMaxCertifiedReach = 1024;

// One circle as the row walk needs it, in the reference's arithmetic.
struct CircleGeometry {
  double cx, cy, r2;
  double R2_outer;  // the ring's outer radius squared; r2 without a ring, so that the outer span is the disk's
  double reach;     // the outer radius
  std::int64_t first, last;            // the rows counted, one of slack each side
  std::int64_t disk_first, disk_last;  // the rows that can have a disk span
  CircleColumns columns;
  double tol;  // CertifiedSpans' margin
  bool has_ring;
};

// CertifiedSpans' margin for lines of a disk of this reach centred `centre` (the larger of |cx|, |cy|) from the
// origin: its end error bound ((|centre| + 2 reach) 2^-23 for the float centre, sqrt and sum), twice over, plus the
// predicate's margin (2e-8 reach < reach 2^-21) and 2^-20 for the rounding of the fractions near 0.
inline double SpanTolerance(double centre, double reach) {
  return reach < kMaxCertifiedReach ? 0x1p-20 + reach * 0x1p-21 + (centre + 2 * reach) * 0x1p-22 : 1.0;
}

// nullopt: the circle is scored as unseen (radius negative or NaN, or reaching past kMaxCoordinatePx).
inline std::optional<CircleGeometry> MakeGeometry(double cx, double cy, double r, double ring_scale) {
  const double r_outer = std::max(r, std::abs(ring_scale) * r);
  if (!(r >= 0) || !(std::abs(cx) + r_outer < kMaxCoordinatePx) || !(std::abs(cy) + r_outer < kMaxCoordinatePx)) {
    return std::nullopt;
  }
  CircleGeometry g;
  g.cx = cx, g.cy = cy, g.r2 = r * r;
  const double r_outer2 = (ring_scale * r) * (ring_scale * r);
  g.has_ring = r_outer2 > g.r2;
  g.R2_outer = g.has_ring ? r_outer2 : g.r2;
  g.reach = g.has_ring ? std::sqrt(r_outer2) : r;
  g.first = static_cast<std::int64_t>(std::floor(cy - g.reach)) - 1;
  g.last = static_cast<std::int64_t>(std::ceil(cy + g.reach)) + 1;
  // Rows further than r + 1 from cy have empty disk spans (dy2 > r2 by far more than rounding), as the
  // reference's own row range for a ring-less circle says: the ring's extra rows need no disk lookups.
  g.disk_first = static_cast<std::int64_t>(std::floor(cy - r)) - 1;
  g.disk_last = static_cast<std::int64_t>(std::ceil(cy + r)) + 1;
  const double f = std::floor(cx);
  const double da = (f - cx) * (f - cx), db = (f + 1 - cx) * (f + 1 - cx);
  g.columns = {cx, da <= db ? f : f + 1, std::min(da, db)};
  g.tol = SpanTolerance(std::abs(cx), g.reach);
  return g;
}

// The disk area of the rows walked so far: rows proven in doubles, rows certified in floats (exact integers
// below kMaxCertifiedReach).
struct DiskArea {
  V proven;
  VF certified;
};

// The disk's and the outer spans of the N rows at dy2 (rows - cy, squared), certified or else proven; proven
// ends are clamped to [0, width] here, certified ones by the index clipping. Their disk areas go to `area`.
HWY_INLINE SpanPair SpansOfRows(const KernelCamera& cam, const CircleGeometry& g, V dy2, DiskArea& area) {
  const D d;
  const DF df;
  SpanPair ends;
  const PairCentres centres =
      PairCentresOf(hn::Set(df, static_cast<float>(g.cx)), hn::Set(df, static_cast<float>(g.tol)));
  if (HWY_LIKELY(CertifiedPair(hn::Sub(hn::Set(d, g.r2), dy2), hn::Sub(hn::Set(d, g.R2_outer), dy2), centres,
                               ends))) {
    area.certified = hn::Add(area.certified, hn::Sub(ends.first_end, ends.first_lo));
    return ends;
  }
  const V one = hn::Set(d, 1.0), width = hn::Set(d, cam.width);
  const auto to_column = [&](V col) { return hn::DemoteTo(df, hn::Min(hn::Max(col, hn::Zero(d)), width)); };
  V lo, hi;
  RowSpans(g.columns, dy2, g.r2, lo, hi);
  area.proven = hn::Add(area.proven, hn::Add(hn::Sub(hi, lo), one));
  ends.first_lo = to_column(lo), ends.first_end = to_column(hn::Add(hi, one));
  RowSpans(g.columns, dy2, g.R2_outer, lo, hi);
  ends.second_lo = to_column(lo), ends.second_end = to_column(hn::Add(hi, one));
  return ends;
}

// Where N rows of the class table start, and the column each row's spans are clipped to. A column in [0, 2^23) as
// a float plus 2^23 has the column in its low mantissa bits: the bit pattern minus 2^23's is the integer, one add
// instead of a checked conversion. The row bases carry the minus.
struct TableRows {
  VU base;
  VF col_max;
};

template <bool kClip>
HWY_INLINE TableRows RowsOfTable(const KernelCamera& cam, std::int64_t class_base, std::int64_t row0, V rows) {
  const D d;
  const DF df;
  const DU du;
  const std::int64_t stride = cam.width + 1;
  TableRows out{hn::Undefined(du), hn::Set(df, cam.width)};
  if (HWY_LIKELY(row0 >= 0 && row0 + static_cast<std::int64_t>(hn::Lanes(d)) <= cam.height)) {
    const VU row_offsets = hn::Mul(hn::Iota(du, 0), hn::Set(du, static_cast<std::uint32_t>(stride)));
    out.base = hn::Add(hn::Set(du, static_cast<std::uint32_t>(class_base + row0 * stride)), row_offsets);
  } else {  // rows outside the image clamp both ends of a span to column 0, so their lookups cancel
    const V zero = hn::Zero(d);
    if constexpr (kClip) {
      const M in_image = hn::And(hn::Ge(rows, zero), hn::Lt(rows, hn::Set(d, cam.height)));
      out.col_max = hn::DemoteTo(df, hn::IfThenElseZero(in_image, hn::Set(d, cam.width)));
    }
    const V base_d = hn::Add(hn::Mul(hn::Min(hn::Max(rows, zero), hn::Set(d, cam.height - 1.0)),
                                     hn::Set(d, static_cast<double>(stride))),
                             hn::Set(d, static_cast<double>(class_base)));
    out.base = hn::BitCast(du, hn::DemoteTo(hn::Rebind<std::int32_t, D>(), base_d));
  }
  out.base = hn::Sub(out.base, hn::BitCast(du, hn::Set(df, 0x1p23f)));
  return out;
}

// The table indices of a run of row vectors, looked up in one tight loop once the run is done: the lookups then
// overlap freely instead of waiting on each vector's lane extracts.
class TableLookups {
 public:
  TableLookups(const std::uint16_t* table, const CircleGeometry& g)
      : table_(table), run_first_(g.first), disk_first_(g.disk_first), disk_last_(g.disk_last) {}

  // The four span ends' indices (disk lo, end, outer lo, end) of the next `queued` of N rows; lanes past those
  // are left out of the run, and overwritten by the next row vector.
  template <bool kClip>
  HWY_INLINE void Queue(const TableRows& rows, const SpanPair& ends, std::size_t queued) {
    const DF df;
    const DU du;
    const auto index = [&](VF col, std::uint32_t* out) {
      if constexpr (kClip) col = hn::Min(hn::Max(col, hn::Zero(df)), rows.col_max);
      hn::Store(hn::Add(rows.base, hn::BitCast(du, hn::Add(col, hn::Set(df, 0x1p23f)))), du, out + queued_);
    };
    index(ends.first_lo, idx_[0]);
    index(ends.first_end, idx_[1]);
    index(ends.second_lo, idx_[2]);
    index(ends.second_end, idx_[3]);
    queued_ += queued;
    if (queued_ + hn::Lanes(du) > kRunRows) LookUp();
  }

  HWY_INLINE void LookUp() {
    // Unrolled: the loop's own compare and branch are a third of a lookup pair's instructions.
#pragma GCC unroll 4
    for (std::size_t j = 0; j < queued_; ++j) outer_sum_ += table_[idx_[3][j]] - table_[idx_[2][j]];
    const auto from = static_cast<std::size_t>(std::clamp<std::int64_t>(disk_first_ - run_first_, 0, queued_));
    const auto to = static_cast<std::size_t>(std::clamp<std::int64_t>(disk_last_ - run_first_ + 1, from, queued_));
#pragma GCC unroll 4
    for (std::size_t j = from; j < to; ++j) disk_sum_ += table_[idx_[1][j]] - table_[idx_[0][j]];
    run_first_ += static_cast<std::int64_t>(queued_);
    queued_ = 0;
  }

  // Class pixel counts never exceed the image's pixel count, so 32 bits hold them.
  std::uint32_t disk_sum() const { return disk_sum_; }
  std::uint32_t outer_sum() const { return outer_sum_; }

 private:
  static constexpr std::size_t kRunRows = 256;
  const std::uint16_t* table_;
  alignas(64) std::uint32_t idx_[4][kRunRows];
  std::size_t queued_ = 0;
  std::int64_t run_first_;  // the row of idx_[.][0]
  std::int64_t disk_first_, disk_last_;
  std::uint32_t disk_sum_ = 0, outer_sum_ = 0;
};

// Walks the circle's rows N at a time. kClip: some row or column may lie outside the image.
template <bool kClip>
HWY_INLINE void CountRows(const KernelCamera& cam, int class_index, const CircleGeometry& g, DiskArea& area,
                          TableLookups& lookups) {
  const D d;
  const auto N = static_cast<std::int64_t>(hn::Lanes(d));
  const std::int64_t class_base = static_cast<std::int64_t>(class_index) * cam.height * (cam.width + 1);
  for (std::int64_t row0 = g.first; row0 <= g.last; row0 += N) {
    const V rows = hn::Add(hn::Set(d, static_cast<double>(row0)), hn::Iota(d, 0));
    const V dy = hn::Sub(rows, hn::Set(d, g.cy)), dy2 = hn::Mul(dy, dy);
    const SpanPair ends = SpansOfRows(cam, g, dy2, area);
    lookups.Queue<kClip>(RowsOfTable<kClip>(cam, class_base, row0, rows), ends,
                         static_cast<std::size_t>(std::min(N, g.last - row0 + 1)));
  }
}

// Whether the circle's rows and columns all lie inside the image, with a column's slack for the float ends.
inline bool InsideImage(const KernelCamera& cam, const CircleGeometry& g) {
  return g.first >= 0 && g.last < cam.height && g.cx - g.reach >= 1 && g.cx + g.reach + 2 <= cam.width;
}

// count_disk of the circle (cx, cy, r) with its ring at ring_scale r, on the camera's table of class_index, row by
// row: the circles the parts cannot count (disk_parts-inl.h).
inline DiskCounts CountCircleRows(const KernelCamera& cam, int class_index, double cx, double cy, double r,
                                  double ring_scale) {
  const std::optional<CircleGeometry> g = MakeGeometry(cx, cy, r, ring_scale);
  if (!g) return {};
  const D d;
  DiskArea area{hn::Zero(d), hn::Zero(DF())};
  TableLookups lookups(cam.table, *g);
  // A circle inside the image needs no clamping: a fifth of a row vector's instructions.
  if (InsideImage(cam, *g)) {
    CountRows<false>(cam, class_index, *g, area, lookups);
  } else {
    CountRows<true>(cam, class_index, *g, area, lookups);
  }
  lookups.LookUp();
  DiskCounts counts;
  counts.inside_area =
      static_cast<std::int64_t>(hn::GetLane(hn::SumOfLanes(d, hn::Add(area.proven, hn::PromoteTo(d, area.certified)))));
  counts.inside_class = lookups.disk_sum();
  counts.ring_class = static_cast<std::int64_t>(lookups.outer_sum()) - lookups.disk_sum();
  return counts;
}

// count_disk of the circle (cx, cy, r) with its ring at ring_scale r, on the camera's table of class_index: in
// parts where they can count it (every lane holding the circle), else row by row.
inline DiskCounts CountCircle(const KernelCamera& cam, int class_index, double cx, double cy, double r,
                              double ring_scale) {
  const D d;
  const V cxv = hn::Set(d, cx), cyv = hn::Set(d, cy), rv = hn::Set(d, r);
  V r_outer2, reach;
  M has_ring;
  if (hn::AllTrue(d, PartsLanes(cam, cxv, cyv, rv, ring_scale, r_outer2, reach, has_ring))) {
    DiskCounts counts[kMaxLanes];
    CountByParts(cam, class_index, cxv, cyv, rv, r_outer2, reach, has_ring, counts);
    return counts[0];
  }
  return CountCircleRows(cam, class_index, cx, cy, r, ring_scale);
}

}  // namespace dualeye::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
