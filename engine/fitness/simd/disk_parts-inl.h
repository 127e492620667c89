// count_disk of N circles at once (N the double lanes; lanes across circles, which share one class table), each
// disk counted in five parts instead of row by row: a core rectangle inside the disk (four lookups in the 2-D
// prefix sums), the caps of rows above and below it (row prefix sums) and the lenses of columns left and right of
// it (column prefix sums, kernel_tables.hpp). Each line, row or column, crosses the disk where its boundary moves
// by a pixel or more per line, so the parts take about 1.2 radii of lines where the row walk takes 2.
//
// The pixel set, and so every count, is the row walk's: count_disk's predicate fl(fl(dx * dx) + fl(dy * dy)) <= R2
// is symmetric in rows and columns (IEEE addition commutes), so a column's span follows from row_spans-inl.h with
// the roles of x and y swapped; and the core's pixels are inside with a margin far beyond rounding.
//
// Lanes across circles rather than across the lines of one circle: the set-up of a circle (its reach, core and
// parts) is done N at a time, and a step's float sqrt and certification, whose latency one circle alone waits
// out, carries N circles. Re-included once per Highway target through simd_kernels.cpp's foreach_target.
#if defined(DUALEYE_SIMD_DISK_PARTS_INL_H_) == defined(HWY_TARGET_TOGGLE)  // NOLINT
#ifdef DUALEYE_SIMD_DISK_PARTS_INL_H_
#undef DUALEYE_SIMD_DISK_PARTS_INL_H_
#else
#define DUALEYE_SIMD_DISK_PARTS_INL_H_
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "engine/fitness/backend.hpp"
#include "engine/fitness/simd/lanes-inl.h"
#include "engine/fitness/simd/row_spans-inl.h"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace dualeye::simd::HWY_NAMESPACE {

// The parts are used from this radius up (below it the core rectangle may hold no lattice point) to an outer reach
// of kMaxPartsReach (the core's area stays under 2^16, so its count is exact from the 16-bit 2-D sums).
constexpr double kMinPartsRadius = 2;
constexpr double kMaxPartsReach = 180;
// Steps a part can take: reach (1 - 1/sqrt 2) plus two lines of rounding, at kMaxPartsReach.
constexpr std::size_t kMaxPartSteps = 56;
constexpr std::size_t kMaxLanes = HWY_MAX_BYTES / 8;

// The columns of N circles' lines, per lane: as CircleColumns, for lines centred on `along`.
struct LaneCentres {
  V along, near, dmin;
};

HWY_INLINE LaneCentres CentresOf(V along) {
  const D d;
  const V f = hn::Floor(along), one = hn::Set(d, 1.0);
  const V fa = hn::Sub(f, along), fb = hn::Sub(hn::Add(f, one), along);
  const V da = hn::Mul(fa, fa), db = hn::Mul(fb, fb);
  const M a_nearer = hn::Le(da, db);
  return {along, hn::IfThenElse(a_nearer, f, hn::Add(f, one)), hn::IfThenElse(a_nearer, da, db)};
}

// One disk of each of N circles: squared radius, its CertifiedSpans margin, the core rectangle (inclusive) and
// every line that can touch the disk.
struct LaneDisks {
  V R2;
  VF tol;
  V core_row0, core_row1, core_col0, core_col1;
  V row_first, row_last, col_first, col_last;
};

HWY_INLINE LaneDisks DisksOf(V cx, V cy, V R2, V reach) {
  const D d;
  const DF df;
  LaneDisks disks;
  disks.R2 = R2;
  // As SpanTolerance (circle_count-inl.h), in lanes.
  const V centre = hn::Max(hn::Abs(cx), hn::Abs(cy));
  disks.tol = hn::DemoteTo(df, hn::Add(hn::Add(hn::Set(d, 0x1p-20), hn::Mul(reach, hn::Set(d, 0x1p-21))),
                                       hn::Mul(hn::Add(centre, hn::Add(reach, reach)), hn::Set(d, 0x1p-22))));
  // A lattice point within a of the centre on both axes is inside the real disk by at least 2.8e-3 reach in R2,
  // far beyond the predicate's rounding, so the whole core rectangle is counted.
  const V a = hn::Sub(hn::Mul(reach, hn::Set(d, 0.70710678118654752)), hn::Set(d, 1e-3));
  disks.core_row0 = hn::Ceil(hn::Sub(cy, a)), disks.core_row1 = hn::Floor(hn::Add(cy, a));
  disks.core_col0 = hn::Ceil(hn::Sub(cx, a)), disks.core_col1 = hn::Floor(hn::Add(cx, a));
  // A line further than reach (1 + 1e-9) from the centre is empty: fl(d * d) exceeds R2 there, by far more than
  // the rounding of d, d * d and reach. So the parts need no line of slack, as the row walk does.
  const V bound = hn::Mul(reach, hn::Set(d, 1 + 1e-9));
  disks.row_first = hn::Ceil(hn::Sub(cy, bound)), disks.row_last = hn::Floor(hn::Add(cy, bound));
  disks.col_first = hn::Ceil(hn::Sub(cx, bound)), disks.col_last = hn::Floor(hn::Add(cx, bound));
  return disks;
}

// The lookups of one disk of N circles, queued as index vectors (lane j holds circle j's; 32-bit two's complement)
// and summed per lane in one tight loop. A vector's slot is fixed by its step and part, not by a running count: a
// count kept here would be reloaded after every vector store, which may alias it.
class LaneLookups {
 public:
  HWY_INLINE void Queue(std::size_t slot, VU lo, VU end) {
    const DU du;
    const std::size_t at = slot * hn::Lanes(du);
    hn::Store(lo, du, lo_ + at);
    hn::Store(end, du, end_ + at);
  }

  // The lookups of slots [0, slots), all queued.
  void Sum(const std::uint16_t* table, std::size_t slots, std::uint32_t* sums) const {
    const std::size_t N = hn::Lanes(DU());
    for (std::size_t j = 0; j < N; ++j) sums[j] = 0;
    for (std::size_t e = 0; e < slots * N; e += N) {
#pragma GCC unroll 8
      for (std::size_t j = 0; j < N; ++j) {
        // Signed: a line past the image's first row or column indexes the guard before the tables.
        sums[j] += table[static_cast<std::int32_t>(end_[e + j])] - table[static_cast<std::int32_t>(lo_[e + j])];
      }
    }
  }

 private:
  alignas(64) std::uint32_t lo_[4 * kMaxPartSteps * kMaxLanes], end_[4 * kMaxPartSteps * kMaxLanes];
};

// The spans of the lanes that CertifiedPair left unsettled (settled[part * N + j] zero), proven one lane at a
// time as count_disk's row_span settles them; the others keep their certified ends. ends: first_lo, first_end,
// second_lo, second_end, N lanes each, read and rewritten (in memory, so that the certified path keeps its
// vectors in registers).
HWY_NOINLINE inline void ProveLanes(const LaneCentres& centres, V R2, V d2a, V d2b, const float* settled,
                                    float* ends) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  alignas(64) double along[kMaxLanes], near[kMaxLanes], dmin[kMaxLanes], r2[kMaxLanes], d2[2][kMaxLanes];
  hn::Store(centres.along, d, along), hn::Store(centres.near, d, near), hn::Store(centres.dmin, d, dmin);
  hn::Store(R2, d, r2), hn::Store(d2a, d, d2[0]), hn::Store(d2b, d, d2[1]);
  for (std::size_t part = 0; part < 2; ++part) {
    float* lo = ends + 2 * part * N;
    float* end = lo + N;
    for (std::size_t j = 0; j < N; ++j) {
      if (settled[part * N + j] != 0) continue;
      const RowPredicate p{along[j], d2[part][j], r2[j]};
      double l = near[j], h = near[j] - 1;
      if (dmin[j] + d2[part][j] <= r2[j]) {  // as RowSpans: nonempty exactly when the nearer column is inside
        const double w = std::sqrt(std::max(r2[j] - d2[part][j], 0.0));
        l = std::ceil(along[j] - w), h = std::floor(along[j] + w);
        SettleSpan(p, near[j], l, h);
      }
      lo[j] = static_cast<float>(l), end[j] = static_cast<float>(h + 1);
    }
  }
}

// Two parts of one kind (the caps, or the lenses) of one disk of N circles, walked outwards from the core one line
// a step: lines past a part's last are further out, beyond the disk, so they are empty (their lookups cancel and
// add no area). kColumns: the lines are columns, whose spans are cut to the core's rows (the caps hold the rest).
template <bool kColumns>
class LanePartWalk {
 public:
  LanePartWalk(const KernelCamera& cam, std::uint32_t table_base, const LaneDisks& disks, V cx, V cy)
      : disks_(disks), across_(kColumns ? cx : cy), centres_(CentresOf(kColumns ? cy : cx)) {
    const D d;
    const V one = hn::Set(d, 1.0);
    start_a_ = hn::Sub(kColumns ? disks.core_col0 : disks.core_row0, one);
    start_b_ = hn::Add(kColumns ? disks.core_col1 : disks.core_row1, one);
    const V steps_a = hn::Sub(start_a_, hn::Sub(kColumns ? disks.col_first : disks.row_first, one));
    const V steps_b = hn::Sub(hn::Add(kColumns ? disks.col_last : disks.row_last, one), start_b_);
    steps_ = static_cast<std::int64_t>(hn::GetLane(hn::MaxOfLanes(d, hn::Max(steps_a, steps_b))));
    // Where each lane's first line starts in the table (rows are width + 1 entries apart, columns 1). A position
    // in [0, 2^23) as a float plus 2^23 has it in its low mantissa bits (see circle_count-inl.h), so the bases carry
    // minus 2^23's bit pattern. Lines past a part's end may lie past the image, up to kMaxPartSteps lines: the
    // tables' guard (kernel_tables.hpp) keeps their lookups, which cancel, inside the allocation.
    const double line_stride = kColumns ? 1.0 : cam.width + 1.0;
    const V base = hn::Set(d, static_cast<double>(table_base) - hn::GetLane(hn::BitCast(DU(), hn::Set(DF(), 0x1p23f))));
    const auto to_index = [&](V line) {
      const V index = hn::Add(base, hn::Mul(line, hn::Set(d, line_stride)));
      return hn::BitCast(DU(), hn::DemoteTo(hn::Rebind<std::int32_t, D>(), index));
    };
    base_a_ = to_index(start_a_), base_b_ = to_index(start_b_);
    line_stride_ = static_cast<std::uint32_t>(line_stride);
    width_ = static_cast<float>(cam.width);
    pair_centres_ = PairCentresOf(hn::DemoteTo(DF(), centres_.along), disks.tol);
    core_lo_ = hn::DemoteTo(DF(), disks.core_row0);
    core_end_ = hn::DemoteTo(DF(), hn::Add(disks.core_row1, one));
  }

  std::int64_t steps() const { return steps_; }

  // Line i of both parts, queued in lookups' slots `slot` and slot + 1.
  HWY_INLINE void Step(std::int64_t i, VF& area, LaneLookups& lookups, std::size_t slot) const {
    const D d;
    const DF df;
    const DU du;
    const V step = hn::Set(d, static_cast<double>(i));
    const V line_a = hn::Sub(start_a_, step), line_b = hn::Add(start_b_, step);
    const V da = hn::Sub(line_a, across_), db = hn::Sub(line_b, across_);
    const V d2a = hn::Mul(da, da), d2b = hn::Mul(db, db);
    SpanPair s;
    alignas(64) float settled[2 * kMaxLanes];
    if (HWY_UNLIKELY(
            !CertifiedPair(hn::Sub(disks_.R2, d2a), hn::Sub(disks_.R2, d2b), pair_centres_, s, settled))) {
      const std::size_t N = hn::Lanes(df);
      alignas(64) float ends[4 * kMaxLanes];
      hn::Store(s.first_lo, df, ends), hn::Store(s.first_end, df, ends + N);
      hn::Store(s.second_lo, df, ends + 2 * N), hn::Store(s.second_end, df, ends + 3 * N);
      ProveLanes(centres_, disks_.R2, d2a, d2b, settled, ends);
      s.first_lo = hn::Load(df, ends), s.first_end = hn::Load(df, ends + N);
      s.second_lo = hn::Load(df, ends + 2 * N), s.second_end = hn::Load(df, ends + 3 * N);
    }
    if constexpr (kColumns) {
      s.first_lo = hn::Max(s.first_lo, core_lo_), s.second_lo = hn::Max(s.second_lo, core_lo_);
      s.first_end = hn::Max(hn::Min(s.first_end, core_end_), s.first_lo);
      s.second_end = hn::Max(hn::Min(s.second_end, core_end_), s.second_lo);
    }
    area = hn::Add(area, hn::Add(hn::Sub(s.first_end, s.first_lo), hn::Sub(s.second_end, s.second_lo)));
    const auto index = [&](VU line_base, VF position) {
      if constexpr (kColumns) position = hn::Mul(position, hn::Set(df, width_));
      return hn::Add(line_base, hn::BitCast(du, hn::Add(position, hn::Set(df, 0x1p23f))));
    };
    const VU offset = hn::Set(du, static_cast<std::uint32_t>(i) * line_stride_);
    const VU base_a = hn::Sub(base_a_, offset), base_b = hn::Add(base_b_, offset);
    lookups.Queue(slot, index(base_a, s.first_lo), index(base_a, s.first_end));
    lookups.Queue(slot + 1, index(base_b, s.second_lo), index(base_b, s.second_end));
  }

 private:
  const LaneDisks& disks_;
  V across_;
  LaneCentres centres_;
  V start_a_, start_b_;
  VU base_a_, base_b_;
  PairCentres pair_centres_;
  VF core_lo_, core_end_;
  std::int64_t steps_;
  std::uint32_t line_stride_;
  float width_;
};

// The lanes of N circles (cx, cy, r) with their ring at ring_scale r that the parts can count: inside the image
// with a line of slack (as the row walk's unclamped case), r >= kMinPartsRadius, the outer reach up to
// kMaxPartsReach, with the parts' tables written and (height + 1) width under 2^23.
HWY_INLINE M PartsLanes(const KernelCamera& cam, V cx, V cy, V r, double ring_scale, V& r_outer2, V& reach,
                        M& has_ring) {
  const D d;
  const V r2 = hn::Mul(r, r), ring_r = hn::Mul(hn::Set(d, ring_scale), r);
  r_outer2 = hn::Mul(ring_r, ring_r);
  has_ring = hn::Gt(r_outer2, r2);
  reach = hn::IfThenElse(has_ring, hn::Sqrt(r_outer2), r);
  const V first = hn::Sub(hn::Floor(hn::Sub(cy, reach)), hn::Set(d, 1.0));
  const V last = hn::Add(hn::Ceil(hn::Add(cy, reach)), hn::Set(d, 1.0));
  M ok = hn::And(hn::Ge(first, hn::Zero(d)), hn::Lt(last, hn::Set(d, cam.height)));
  ok = hn::And(ok, hn::And(hn::Ge(hn::Sub(cx, reach), hn::Set(d, 1.0)),
                           hn::Le(hn::Add(hn::Add(cx, reach), hn::Set(d, 2.0)), hn::Set(d, cam.width))));
  ok = hn::And(ok, hn::And(hn::Ge(r, hn::Set(d, kMinPartsRadius)), hn::Le(reach, hn::Set(d, kMaxPartsReach))));
  if (cam.columns_offset == 0 || static_cast<std::int64_t>(cam.height + 1) * cam.width >= (std::int64_t{1} << 23)) {
    return hn::FirstN(d, 0);
  }
  return ok;
}

// count_disk of the N circles on the camera's tables of class_index into counts[0 .. N), for the lanes `lanes`
// (PartsLanes); other lanes' counts are unspecified. The caller passes those lanes a circle of `lanes`, so that
// their walks stay as short and their tables as near as the others'.
inline void CountByParts(const KernelCamera& cam, int class_index, V cx, V cy, V r, V r_outer2, V reach, M has_ring,
                         DiskCounts* counts) {
  const D d;
  const DF df;
  const std::size_t N = hn::Lanes(d);
  const auto k = static_cast<std::uint32_t>(class_index), w = static_cast<std::uint32_t>(cam.width),
             h = static_cast<std::uint32_t>(cam.height);
  const std::uint32_t rows_base = k * h * (w + 1), columns_base = cam.columns_offset + k * (h + 1) * w;
  const bool any_ring = !hn::AllFalse(d, has_ring);
  const LaneDisks disk = DisksOf(cx, cy, hn::Mul(r, r), r);
  // Without a ring the outer disk is the disk (its lookups are then not made).
  const LaneDisks outer = DisksOf(cx, cy, hn::IfThenElse(has_ring, r_outer2, hn::Mul(r, r)), reach);
  const LanePartWalk<false> disk_caps(cam, rows_base, disk, cx, cy), outer_caps(cam, rows_base, outer, cx, cy);
  const LanePartWalk<true> disk_lenses(cam, columns_base, disk, cx, cy), outer_lenses(cam, columns_base, outer, cx, cy);
  VF area = hn::Zero(df), unused_area = hn::Zero(df);
  LaneLookups disk_lookups, outer_lookups;
  const std::int64_t disk_steps = std::max(disk_caps.steps(), disk_lenses.steps());
  const std::int64_t outer_steps = any_ring ? std::max(outer_caps.steps(), outer_lenses.steps()) : 0;
  // Four slots a step: the caps' two lines, then the lenses'.
  for (std::int64_t i = 0; i < std::max(disk_steps, outer_steps); ++i) {
    const auto slot = static_cast<std::size_t>(4 * i);
    if (i < disk_steps) {
      disk_caps.Step(i, area, disk_lookups, slot);
      disk_lenses.Step(i, area, disk_lookups, slot + 2);
    }
    if (i < outer_steps) {
      outer_caps.Step(i, unused_area, outer_lookups, slot);
      outer_lenses.Step(i, unused_area, outer_lookups, slot + 2);
    }
  }
  // outer_sums is read only where ring[j] != 0, which implies any_ring; zeroed as GCC cannot see that.
  std::uint32_t disk_sums[kMaxLanes], outer_sums[kMaxLanes] = {};
  disk_lookups.Sum(cam.table, static_cast<std::size_t>(4 * disk_steps), disk_sums);
  if (any_ring) outer_lookups.Sum(cam.table, static_cast<std::size_t>(4 * outer_steps), outer_sums);
  // The core rectangles, from the 2-D sums modulo 2^16: exact below kMaxPartsReach.
  const std::uint16_t* squares = cam.table + cam.squares_offset + k * (h + 1) * (w + 1);
  alignas(64) double bounds[2][4][kMaxLanes], ring[kMaxLanes];
  alignas(64) float areas[kMaxLanes];
  const LaneDisks* disks[2] = {&disk, &outer};
  for (int which = 0; which < 2; ++which) {
    hn::Store(disks[which]->core_row0, d, bounds[which][0]);
    hn::Store(hn::Add(disks[which]->core_row1, hn::Set(d, 1.0)), d, bounds[which][1]);
    hn::Store(disks[which]->core_col0, d, bounds[which][2]);
    hn::Store(hn::Add(disks[which]->core_col1, hn::Set(d, 1.0)), d, bounds[which][3]);
  }
  hn::Store(hn::IfThenElseZero(has_ring, hn::Set(d, 1.0)), d, ring);
  hn::Store(area, df, areas);
  for (std::size_t j = 0; j < N; ++j) {
    const auto core = [&](int which) {
      const auto bound = [&](int k) { return static_cast<std::uint32_t>(bounds[which][k][j]); };
      const std::uint32_t r0 = bound(0), r1 = bound(1), c0 = bound(2), c1 = bound(3);
      const auto at = [&](std::uint32_t row, std::uint32_t col) { return squares[row * (w + 1) + col]; };
      return static_cast<std::uint16_t>(at(r1, c1) - at(r0, c1) - at(r1, c0) + at(r0, c0));
    };
    DiskCounts& out = counts[j];
    out = {};
    out.inside_class = disk_sums[j] + core(0);
    out.inside_area = static_cast<std::int64_t>(bounds[0][1][j] - bounds[0][0][j]) *
                          static_cast<std::int64_t>(bounds[0][3][j] - bounds[0][2][j]) +
                      static_cast<std::int64_t>(areas[j]);
    if (ring[j] != 0) out.ring_class = static_cast<std::int64_t>(outer_sums[j] + core(1)) - out.inside_class;
  }
}

}  // namespace dualeye::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
