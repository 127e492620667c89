// The columns of a circle's rows, N rows at a time: the span where count_disk's predicate
// (col - cx)^2 + dy2 <= R2 holds, certified from a float sqrt or proven end by end. Re-included once per Highway
// target through simd_kernels.cpp's foreach_target.
#if defined(DUALEYE_SIMD_ROW_SPANS_INL_H_) == defined(HWY_TARGET_TOGGLE)  // NOLINT
#ifdef DUALEYE_SIMD_ROW_SPANS_INL_H_
#undef DUALEYE_SIMD_ROW_SPANS_INL_H_
#else
#define DUALEYE_SIMD_ROW_SPANS_INL_H_
#endif

#include <algorithm>
#include <cstddef>

#include "engine/fitness/simd/lanes-inl.h"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace dualeye::simd::HWY_NAMESPACE {

// One row's span of (col - cx)^2 + dy2 <= R2, the defining predicate of count_disk.
struct RowPredicate {
  double cx, dy2, R2;
  bool inside(double col) const {
    const double dx = col - cx;
    return dx * dx + dy2 <= R2;
  }
};

// The slow exact search, for the rare lane where the sqrt guess was not settled in one step. `near` is inside.
HWY_NOINLINE inline void SettleSpan(const RowPredicate& p, double near, double& lo, double& hi) {
  lo = std::min(lo, near);
  while (p.inside(lo - 1)) --lo;
  while (!p.inside(lo)) ++lo;
  hi = std::max(hi, near);
  while (p.inside(hi + 1)) ++hi;
  while (!p.inside(hi)) --hi;
}

// Per circle: the predicate is monotone in the rounded |col - cx|, so the columns of a row are an interval
// around cx, and it is empty exactly when the nearer of floor(cx), floor(cx) + 1 is outside.
struct CircleColumns {
  double cx, near, dmin;
};

// Lanes of lo, hi where `unsettled` is set, settled one by one.
HWY_INLINE void SettleLanes(const CircleColumns& cc, M unsettled, V dy2, double R2, V& lo, V& hi) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  alignas(64) double lo_a[HWY_MAX_BYTES / 8], hi_a[HWY_MAX_BYTES / 8], dy2_a[HWY_MAX_BYTES / 8],
      bad_a[HWY_MAX_BYTES / 8];
  hn::Store(lo, d, lo_a);
  hn::Store(hi, d, hi_a);
  hn::Store(dy2, d, dy2_a);
  hn::Store(hn::IfThenElseZero(unsettled, hn::Set(d, 1.0)), d, bad_a);
  for (std::size_t j = 0; j < N; ++j) {
    if (bad_a[j] != 0) SettleSpan({cc.cx, dy2_a[j], R2}, cc.near, lo_a[j], hi_a[j]);
  }
  lo = hn::Load(d, lo_a);
  hi = hn::Load(d, hi_a);
}

// Spans of N rows: lo, hi (empty as near, near - 1). ceil/floor of cx -+ ~sqrt(R2 - dy2) is proven exact when lo
// is inside and lo - 1 is not (likewise hi); other lanes are settled one by one.
HWY_INLINE void RowSpans(const CircleColumns& cc, V dy2, double R2, V& lo, V& hi) {
  const D d;
  const V one = hn::Set(d, 1.0), cxv = hn::Set(d, cc.cx), R2v = hn::Set(d, R2), nearv = hn::Set(d, cc.near);
  const auto inside = [&](V col) {
    const V dx = hn::Sub(col, cxv);
    return hn::Le(hn::Add(hn::Mul(dx, dx), dy2), R2v);
  };
  const M nonempty = hn::Le(hn::Add(hn::Set(d, cc.dmin), dy2), R2v);
  // A float sqrt is several times cheaper than a double one and off by ~1e-7 of the width, so a guess is almost
  // always settled by the checks below.
  const DF df;
  const V w = hn::PromoteTo(d, hn::Sqrt(hn::DemoteTo(df, hn::Max(hn::Sub(R2v, dy2), hn::Zero(d)))));
  const V l = hn::Ceil(hn::Sub(cxv, w)), h = hn::Floor(hn::Add(cxv, w));
  const M exact =
      hn::And(hn::AndNot(inside(hn::Sub(l, one)), inside(l)), hn::AndNot(inside(hn::Add(h, one)), inside(h)));
  lo = hn::IfThenElse(nonempty, l, nearv);
  hi = hn::IfThenElse(nonempty, h, hn::Sub(nearv, one));
  const M unsettled = hn::AndNot(exact, nonempty);
  if (HWY_LIKELY(hn::AllFalse(d, unsettled))) return;
  SettleLanes(cc, unsettled, dy2, R2, lo, hi);
}

// Spans of N rows from a float sqrt, certified rather than proven end by end. The reference's span is the set of
// columns where the double predicate holds; that predicate agrees with the real-number disk
// |col - cx| <= W = sqrt(R2 - dy2) wherever the real boundary cx -+ W lies more than ~2e-8 * reach from every
// column (its rounding is ~4 ulp of the squared distance). The float ends e = cx -+ ~W are within
// (|cx| + 2 reach) * 2^-23 of the real ones, so when both lie further than `tol` (which covers both margins, see
// CircleGeometry) from an integer, ceil/floor of e are the reference's ends. A row with R2 < dy2 (exact in the
// sign of the double difference) gets W = 0: empty, as the predicate is, once cx itself is certified off the
// lattice. Returns the lanes certified; the others' lo, end (= hi + 1) are unspecified. w2: R2 - dy2, demoted.
template <class DFloat, class VFloat = hn::Vec<DFloat>>
HWY_INLINE hn::Mask<DFloat> CertifiedSpans(DFloat df, VFloat w2, VFloat cxf, VFloat tol, VFloat one_minus_tol,
                                           VFloat& lo, VFloat& end) {
  const VFloat w = hn::Sqrt(hn::Max(w2, hn::Zero(df)));
  const VFloat e_lo = hn::Sub(cxf, w), e_hi = hn::Add(cxf, w);
  const VFloat h = hn::Floor(e_hi);
  lo = hn::Ceil(e_lo);
  const VFloat f_lo = hn::Sub(lo, e_lo), f_hi = hn::Sub(e_hi, h);
  end = hn::Add(h, hn::Set(df, 1.0f));
  return hn::And(hn::Gt(hn::Min(f_lo, f_hi), tol), hn::Lt(hn::Max(f_lo, f_hi), one_minus_tol));
}

// The spans of two vectors of N lines on the same centres `along` (lane j's centre and margin `tol` shared by lane
// j of both: the disk's and the outer span of N rows, or N lines of each of two parts of N disks), from their
// w2 = R2 - d2 in doubles: both in one vector of twice the lanes, so the float work is done once, except on the
// scalar target, whose one lane cannot be doubled.
struct SpanPair {
  VF first_lo, first_end, second_lo, second_end;
};

// The centres and margins of a pair's lines as CertifiedPair takes them: on targets with more than one lane, both
// vectors' in one of twice the lanes, built once for all the lines of a walk.
#if HWY_TARGET == HWY_SCALAR
struct PairCentres {
  VF along, tol, one_minus_tol;
};

HWY_INLINE PairCentres PairCentresOf(VF along, VF tol) { return {along, tol, hn::Sub(hn::Set(DF(), 1.0f), tol)}; }
#else
struct PairCentres {
  hn::Vec<hn::Twice<DF>> along, tol, one_minus_tol;
};

HWY_INLINE PairCentres PairCentresOf(VF along, VF tol) {
  const hn::Twice<DF> df2;
  const auto tol2 = hn::Combine(df2, tol, tol);
  return {hn::Combine(df2, along, along), tol2, hn::Sub(hn::Set(df2, 1.0f), tol2)};
}
#endif

// Whether every lane of both vectors is certified. Where one is not and `settled` is given, settled[j] (first)
// and settled[N + j] (second) are nonzero for the lanes that are, so that only the others need the proof.
HWY_INLINE bool CertifiedPair(V w2_first, V w2_second, const PairCentres& c, SpanPair& ends,
                              float* settled = nullptr) {
  const DF df;
  const VF w2_a = hn::DemoteTo(df, w2_first), w2_b = hn::DemoteTo(df, w2_second);
#if HWY_TARGET == HWY_SCALAR
  const auto first = CertifiedSpans(df, w2_a, c.along, c.tol, c.one_minus_tol, ends.first_lo, ends.first_end);
  const auto second = CertifiedSpans(df, w2_b, c.along, c.tol, c.one_minus_tol, ends.second_lo, ends.second_end);
  if (HWY_LIKELY(hn::AllTrue(df, hn::And(first, second)))) return true;
  if (settled) {
    hn::Store(hn::VecFromMask(df, first), df, settled);
    hn::Store(hn::VecFromMask(df, second), df, settled + 1);
  }
  return false;
#else
  const hn::Twice<DF> df2;
  hn::Vec<decltype(df2)> lo, end;
  const auto certified =
      CertifiedSpans(df2, hn::Combine(df2, w2_b, w2_a), c.along, c.tol, c.one_minus_tol, lo, end);
  ends.first_lo = hn::LowerHalf(df, lo), ends.second_lo = hn::UpperHalf(df, lo);
  ends.first_end = hn::LowerHalf(df, end), ends.second_end = hn::UpperHalf(df, end);
  if (HWY_LIKELY(hn::AllTrue(df2, certified))) return true;
  if (settled) hn::StoreU(hn::VecFromMask(df2, certified), df2, settled);
  return false;
#endif
}

}  // namespace dualeye::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
