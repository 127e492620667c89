// The simd backend's kernels, compiled once per instruction set (Highway's foreach_target) and picked at run
// time. Every double operation repeats the scalar reference's, in its order (the engine is built without FMA
// contraction), so circles, counts and fitness come out bit-identical: lanes run across poses for the
// projection and across rows for the spans.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/fitness/simd/simd_kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <algorithm>
#include <cmath>
#include <string_view>
#include <type_traits>

#include "engine/fitness/simd/simd_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace dualeye {
namespace simd {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

// Poses are projected this many at a time; a multiple of every target's lane count.
constexpr std::size_t kBlock = 64;
// As disk_counts.cpp: circles reaching beyond this are scored as unseen.
constexpr double kMaxCoordinatePx = 1e7;

struct V3 {
  V x, y, z;
};

HWY_INLINE V3 Cross(const V3& a, const V3& b) {
  return {hn::Sub(hn::Mul(a.y, b.z), hn::Mul(a.z, b.y)), hn::Sub(hn::Mul(a.z, b.x), hn::Mul(a.x, b.z)),
          hn::Sub(hn::Mul(a.x, b.y), hn::Mul(a.y, b.x))};
}

// Eigen 3.4's quaternion * vector (_transformVector), then + t: uv = 2 (q x v); v + w uv + q x uv.
HWY_INLINE V3 Apply(const V3& q, V w, const V3& t, const V3& v) {
  V3 uv = Cross(q, v);
  uv = {hn::Add(uv.x, uv.x), hn::Add(uv.y, uv.y), hn::Add(uv.z, uv.z)};
  const V3 quv = Cross(q, uv);
  return {hn::Add(hn::Add(hn::Add(v.x, hn::Mul(w, uv.x)), quv.x), t.x),
          hn::Add(hn::Add(hn::Add(v.y, hn::Mul(w, uv.y)), quv.y), t.y),
          hn::Add(hn::Add(hn::Add(v.z, hn::Mul(w, uv.z)), quv.z), t.z)};
}

// CameraModel::distort_to_pixel, term by term.
HWY_INLINE void Distort(const KernelCamera& cam, V x, V y, V& px, V& py) {
  const D d;
  const auto c = [&](double value) { return hn::Set(d, value); };
  const double* k = cam.k;
  const V one = c(1.0), two = c(2.0);
  const V r2 = hn::Add(hn::Mul(x, x), hn::Mul(y, y)), r4 = hn::Mul(r2, r2), r6 = hn::Mul(r4, r2);
  const V a1 = hn::Mul(hn::Mul(two, x), y);
  const V a2 = hn::Add(r2, hn::Mul(hn::Mul(two, x), x));
  const V a3 = hn::Add(r2, hn::Mul(hn::Mul(two, y), y));
  const V cdist = hn::Add(hn::Add(hn::Add(one, hn::Mul(c(k[0]), r2)), hn::Mul(c(k[1]), r4)), hn::Mul(c(k[4]), r6));
  const V icdist2 = hn::Div(
      one, hn::Add(hn::Add(hn::Add(one, hn::Mul(c(k[5]), r2)), hn::Mul(c(k[6]), r4)), hn::Mul(c(k[7]), r6)));
  const V xd0 = hn::Add(hn::Add(hn::Add(hn::Add(hn::Mul(hn::Mul(x, cdist), icdist2), hn::Mul(c(k[2]), a1)),
                                        hn::Mul(c(k[3]), a2)),
                                hn::Mul(c(k[8]), r2)),
                        hn::Mul(c(k[9]), r4));
  const V yd0 = hn::Add(hn::Add(hn::Add(hn::Add(hn::Mul(hn::Mul(y, cdist), icdist2), hn::Mul(c(k[2]), a3)),
                                        hn::Mul(c(k[3]), a1)),
                                hn::Mul(c(k[10]), r2)),
                        hn::Mul(c(k[11]), r4));
  const double* t = cam.tilt;
  const auto row = [&](int i) {
    return hn::Add(hn::Add(hn::Mul(c(t[3 * i]), xd0), hn::Mul(c(t[3 * i + 1]), yd0)), c(t[3 * i + 2]));
  };
  const V tx = row(0), ty = row(1), tz = row(2);
  const V inv_proj = hn::IfThenElse(hn::Ne(tz, hn::Zero(d)), hn::Div(one, tz), one);
  px = hn::Add(hn::Mul(hn::Mul(c(cam.fx), inv_proj), tx), c(cam.cx));
  py = hn::Add(hn::Mul(hn::Mul(c(cam.fy), inv_proj), ty), c(cam.cy));
}

// project_sphere: the silhouette ellipse's four vertices through the lens, their centroid and the geometric
// mean of the half spans. Lanes that are not visible hold garbage.
HWY_INLINE M ProjectSphere(const KernelCamera& cam, const V3& C, V r, V& out_cx, V& out_cy, V& out_r) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), half = hn::Set(d, 0.5);
  const V rr = hn::Mul(r, r);
  const V xy2 = hn::Add(hn::Mul(C.x, C.x), hn::Mul(C.y, C.y));
  const V k = hn::Sub(hn::Add(xy2, hn::Mul(C.z, C.z)), rr);
  const V Dz = hn::Sub(hn::Mul(C.z, C.z), rr);
  M visible = hn::And(hn::And(hn::Gt(k, zero), hn::Gt(C.z, zero)), hn::Gt(Dz, zero));
  const V s = hn::Sqrt(xy2);
  const V zd = hn::Div(C.z, Dz);
  const V ex = hn::Mul(C.x, zd), ey = hn::Mul(C.y, zd);
  const M s_pos = hn::Gt(s, zero);
  const V mx = hn::IfThenElse(s_pos, hn::Div(C.x, s), one);
  const V my = hn::IfThenElse(s_pos, hn::Div(C.y, s), zero);
  const V semi_major = hn::Div(hn::Mul(r, hn::Sqrt(k)), Dz);
  const V semi_minor = hn::Div(r, hn::Sqrt(Dz));
  const V nx = hn::Neg(my), ny = mx;  // the minor axis
  const V vx[4] = {hn::Add(ex, hn::Mul(semi_major, mx)), hn::Sub(ex, hn::Mul(semi_major, mx)),
                   hn::Add(ex, hn::Mul(semi_minor, nx)), hn::Sub(ex, hn::Mul(semi_minor, nx))};
  const V vy[4] = {hn::Add(ey, hn::Mul(semi_major, my)), hn::Sub(ey, hn::Mul(semi_major, my)),
                   hn::Add(ey, hn::Mul(semi_minor, ny)), hn::Sub(ey, hn::Mul(semi_minor, ny))};
  const V max_radius = hn::Set(d, cam.max_valid_radius);
  V px[4], py[4];
  for (int i = 0; i < 4; ++i) {
    const V norm = hn::Sqrt(hn::Add(hn::Mul(vx[i], vx[i]), hn::Mul(vy[i], vy[i])));
    visible = hn::And(visible, hn::Le(norm, max_radius));
    Distort(cam, vx[i], vy[i], px[i], py[i]);
  }
  const V quarter = hn::Set(d, 0.25);
  out_cx = hn::Mul(quarter, hn::Add(hn::Add(hn::Add(px[0], px[1]), px[2]), px[3]));
  out_cy = hn::Mul(quarter, hn::Add(hn::Add(hn::Add(py[0], py[1]), py[2]), py[3]));
  const auto half_span = [&](int a, int b) {
    const V dx = hn::Sub(px[a], px[b]), dy = hn::Sub(py[a], py[b]);
    return hn::Mul(half, hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy))));
  };
  out_r = hn::Sqrt(hn::Mul(half_span(0, 1), half_span(2, 3)));
  return visible;
}

// Circles of one block of poses, [camera][sphere][pose in block].
struct BlockCircles {
  explicit BlockCircles(std::size_t spheres) : cx(2 * spheres * kBlock), cy(cx.size()), r(cx.size()), visible(cx.size()) {}
  std::vector<double> cx, cy, r, visible;
};

void ProjectBlock(const KernelModel& model, const Transform* poses, std::size_t n, BlockCircles& out) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  alignas(64) double soa[7][kBlock];
  for (std::size_t i = 0; i < kBlock; ++i) {
    const Transform& T = poses[std::min(i, n - 1)];  // padding lanes repeat the last pose
    soa[0][i] = T.rotation.x(), soa[1][i] = T.rotation.y(), soa[2][i] = T.rotation.z(), soa[3][i] = T.rotation.w();
    soa[4][i] = T.translation_mm.x(), soa[5][i] = T.translation_mm.y(), soa[6][i] = T.translation_mm.z();
  }
  const auto c = [&](double value) { return hn::Set(d, value); };
  const V3 q_rl{c(model.right_left_q[0]), c(model.right_left_q[1]), c(model.right_left_q[2])};
  const V w_rl = c(model.right_left_q[3]);
  const V3 t_rl{c(model.right_left_t[0]), c(model.right_left_t[1]), c(model.right_left_t[2])};
  const std::size_t spheres = model.spheres.size();
  const std::size_t padded = (n + N - 1) / N * N;
  for (std::size_t i = 0; i < padded; i += N) {
    const V3 q{hn::Load(d, soa[0] + i), hn::Load(d, soa[1] + i), hn::Load(d, soa[2] + i)};
    const V w = hn::Load(d, soa[3] + i);
    const V3 t{hn::Load(d, soa[4] + i), hn::Load(d, soa[5] + i), hn::Load(d, soa[6] + i)};
    for (std::size_t s = 0; s < spheres; ++s) {
      const KernelSphere& sphere = model.spheres[s];
      V3 C = Apply(q, w, t, {c(sphere.x), c(sphere.y), c(sphere.z)});
      for (int cam = 0; cam < 2; ++cam) {
        if (cam == 1) C = Apply(q_rl, w_rl, t_rl, C);
        V cx, cy, r;
        const M visible = ProjectSphere(model.cameras[cam], C, c(sphere.radius_mm), cx, cy, r);
        const std::size_t at = (cam * spheres + s) * kBlock + i;
        hn::StoreU(cx, d, out.cx.data() + at);
        hn::StoreU(cy, d, out.cy.data() + at);
        hn::StoreU(r, d, out.r.data() + at);
        hn::StoreU(hn::IfThenElseZero(visible, c(1.0)), d, out.visible.data() + at);
      }
    }
  }
}

// One row's span of (col - cx)^2 + dy2 <= R2, the defining predicate of count_disk.
struct RowPredicate {
  double cx, dy2, R2;
  bool inside(double col) const {
    const double dx = col - cx;
    return dx * dx + dy2 <= R2;
  }
};

// The slow exact search, for the rare lane where the sqrt guess was not settled in one step. `near` is inside.
HWY_NOINLINE void SettleSpan(const RowPredicate& p, double near, double& lo, double& hi) {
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
  const hn::Rebind<float, D> df;
  const V w = hn::PromoteTo(d, hn::Sqrt(hn::DemoteTo(df, hn::Max(hn::Sub(R2v, dy2), hn::Zero(d)))));
  const V l = hn::Ceil(hn::Sub(cxv, w)), h = hn::Floor(hn::Add(cxv, w));
  const M exact = hn::And(hn::AndNot(inside(hn::Sub(l, one)), inside(l)), hn::AndNot(inside(hn::Add(h, one)), inside(h)));
  lo = hn::IfThenElse(nonempty, l, nearv);
  hi = hn::IfThenElse(nonempty, h, hn::Sub(nearv, one));
  const M unsettled = hn::AndNot(exact, nonempty);
  if (HWY_LIKELY(hn::AllFalse(d, unsettled))) return;
  const std::size_t N = hn::Lanes(d);
  alignas(64) double lo_a[HWY_MAX_BYTES / 8], hi_a[HWY_MAX_BYTES / 8], dy2_a[HWY_MAX_BYTES / 8],
      bad_a[HWY_MAX_BYTES / 8];
  hn::Store(lo, d, lo_a);
  hn::Store(hi, d, hi_a);
  hn::Store(dy2, d, dy2_a);
  hn::Store(hn::IfThenElseZero(unsettled, one), d, bad_a);
  for (std::size_t j = 0; j < N; ++j) {
    if (bad_a[j] != 0) SettleSpan({cc.cx, dy2_a[j], R2}, cc.near, lo_a[j], hi_a[j]);
  }
  lo = hn::Load(d, lo_a);
  hi = hn::Load(d, hi_a);
}

// Spans of N rows from a float sqrt, certified rather than proven end by end. The reference's span is the set of
// columns where the double predicate holds; that predicate agrees with the real-number disk
// |col - cx| <= W = sqrt(R2 - dy2) wherever the real boundary cx -+ W lies more than ~2e-8 * reach from every
// column (its rounding is ~4 ulp of the squared distance). The float ends e = cx -+ ~W are within
// (|cx| + 2 reach) * 2^-23 of the real ones, so when both lie further than `tol` (which covers both margins, see
// CountCircle) from an integer, ceil/floor of e are the reference's ends. A row with R2 < dy2 (exact in the sign of
// the double difference) gets W = 0: empty, as the predicate is, once cx itself is certified off the lattice.
// Returns false when some lane is not certified; lo, end (= hi + 1) are then unspecified. w2: R2 - dy2, demoted.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE bool CertifiedSpans(DF df, VF w2, VF cxf, VF tol, VF one_minus_tol, VF& lo, VF& end) {
  const VF w = hn::Sqrt(hn::Max(w2, hn::Zero(df)));
  const VF e_lo = hn::Sub(cxf, w), e_hi = hn::Add(cxf, w);
  const VF h = hn::Floor(e_hi);
  lo = hn::Ceil(e_lo);
  const VF f_lo = hn::Sub(lo, e_lo), f_hi = hn::Sub(e_hi, h);
  const auto certified = hn::And(hn::Gt(hn::Min(f_lo, f_hi), tol), hn::Lt(hn::Max(f_lo, f_hi), one_minus_tol));
  end = hn::Add(h, hn::Set(df, 1.0f));
  return hn::AllTrue(df, certified);
}

// The disk's and the outer spans of N rows: both in one vector of twice the lanes, so the float work is done
// once, except on the scalar target, whose one lane cannot be doubled.
template <class DF, class VF = hn::Vec<DF>>
HWY_INLINE bool CertifiedRowSpans(DF df, V dy2, V r2v, V R2_outer_v, float cx, float tol, VF& disk_lo,
                                  VF& disk_end, VF& outer_lo, VF& outer_end) {
  const VF w2_disk = hn::DemoteTo(df, hn::Sub(r2v, dy2)), w2_outer = hn::DemoteTo(df, hn::Sub(R2_outer_v, dy2));
#if HWY_TARGET == HWY_SCALAR
  const VF cxf = hn::Set(df, cx), tol_f = hn::Set(df, tol), one_minus_tol_f = hn::Set(df, 1 - tol);
  return CertifiedSpans(df, w2_disk, cxf, tol_f, one_minus_tol_f, disk_lo, disk_end) &&
         CertifiedSpans(df, w2_outer, cxf, tol_f, one_minus_tol_f, outer_lo, outer_end);
#else
  const hn::Twice<DF> df2;
  hn::Vec<decltype(df2)> lo, end;
  const bool certified = CertifiedSpans(df2, hn::Combine(df2, w2_outer, w2_disk), hn::Set(df2, cx),
                                        hn::Set(df2, tol), hn::Set(df2, 1 - tol), lo, end);
  disk_lo = hn::LowerHalf(df, lo), outer_lo = hn::UpperHalf(df, lo);
  disk_end = hn::LowerHalf(df, end), outer_end = hn::UpperHalf(df, end);
  return certified;
#endif
}

// Past this reach no span is certified: the float area lanes would no longer be exact integers.
constexpr double kMaxCertifiedReach = 1024;

// count_disk over rows in lanes: each row's disk and outer spans, certified or proven (RowSpans), are turned into
// the table indices of their counts (equal when empty or outside the image), queued and looked up scalar;
// unclipped disk areas are summed in lanes.
DiskCounts CountCircle(const KernelCamera& cam, int class_index, double cx, double cy, double r, double ring_scale) {
  const D d;
  const hn::Rebind<float, D> df;
  const hn::Rebind<std::uint32_t, D> du;
  using VF = hn::Vec<decltype(df)>;
  using VU = hn::Vec<decltype(du)>;
  const std::size_t N = hn::Lanes(d);
  const double r_outer = std::max(r, std::abs(ring_scale) * r);
  if (!(r >= 0) || !(std::abs(cx) + r_outer < kMaxCoordinatePx) || !(std::abs(cy) + r_outer < kMaxCoordinatePx)) {
    return {};
  }
  const double r2 = r * r, r_outer2 = (ring_scale * r) * (ring_scale * r);
  const bool has_ring = r_outer2 > r2;
  const double R2_outer = has_ring ? r_outer2 : r2;  // no ring: the outer span is the disk's
  const double reach = has_ring ? std::sqrt(r_outer2) : r;
  const auto first = static_cast<std::int64_t>(std::floor(cy - reach)) - 1;
  const auto last = static_cast<std::int64_t>(std::ceil(cy + reach)) + 1;

  const double f = std::floor(cx);
  const double da = (f - cx) * (f - cx), db = (f + 1 - cx) * (f + 1 - cx);
  const CircleColumns cc{cx, da <= db ? f : f + 1, std::min(da, db)};

  // The end error bound of CertifiedSpans (float cx, sqrt and sum: (|cx| + 2 reach) 2^-23), twice over, plus the
  // predicate's margin (2e-8 reach < reach 2^-21) and 2^-20 for the rounding of the fractions near 0.
  const double tol = reach < kMaxCertifiedReach
                         ? 0x1p-20 + reach * 0x1p-21 + (std::abs(cx) + 2 * reach) * 0x1p-22
                         : 1.0;
  const float tol_f = static_cast<float>(tol), cx_f = static_cast<float>(cx);
  const VF zero_f = hn::Zero(df), width_f = hn::Set(df, cam.width);

  const std::int64_t stride = cam.width + 1;
  const std::int64_t class_base = static_cast<std::int64_t>(class_index) * cam.height * stride;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), cyv = hn::Set(d, cy);
  const V r2v = hn::Set(d, r2), R2_outer_v = hn::Set(d, R2_outer);
  const V width = hn::Set(d, cam.width), height = hn::Set(d, cam.height), last_row = hn::Set(d, cam.height - 1.0);
  const V stride_v = hn::Set(d, static_cast<double>(stride)), class_base_v = hn::Set(d, static_cast<double>(class_base));
  // A column in [0, 2^23) as a float plus 2^23 has the column in its low mantissa bits: the bit pattern minus
  // 2^23's is the integer, one add instead of a checked conversion. The row bases carry the minus.
  const VF magic = hn::Set(df, 0x1p23f);
  const VU magic_bits = hn::BitCast(du, magic);
  const VU row_offsets = hn::Mul(hn::Iota(du, 0), hn::Set(du, static_cast<std::uint32_t>(stride)));
  const std::uint16_t* table = cam.table;
  // Indices of a run of row vectors, looked up in one tight loop once the run is done: the lookups then overlap
  // freely instead of waiting on each vector's lane extracts.
  constexpr std::size_t kRunRows = 256;
  alignas(64) std::uint32_t idx[4][kRunRows];
  std::size_t queued = 0;
  std::int64_t run_first = first;  // the row of idx[.][0]
  // Rows further than r + 1 from cy have empty disk spans (dy2 > r2 by far more than rounding), as the
  // reference's own row range for a ring-less circle says: the ring's extra rows need no disk lookups.
  const auto disk_first = static_cast<std::int64_t>(std::floor(cy - r)) - 1;
  const auto disk_last = static_cast<std::int64_t>(std::ceil(cy + r)) + 1;
  // Class pixel counts never exceed the image's pixel count, so 32 bits hold them.
  std::uint32_t disk_sum = 0, outer_sum = 0;
  const auto look_up = [&] {
    // Unrolled: the loop's own compare and branch are a third of a lookup pair's instructions.
#pragma GCC unroll 4
    for (std::size_t j = 0; j < queued; ++j) outer_sum += table[idx[3][j]] - table[idx[2][j]];
    const auto from = static_cast<std::size_t>(std::clamp<std::int64_t>(disk_first - run_first, 0, queued));
    const auto to = static_cast<std::size_t>(std::clamp<std::int64_t>(disk_last - run_first + 1, from, queued));
#pragma GCC unroll 4
    for (std::size_t j = from; j < to; ++j) disk_sum += table[idx[1][j]] - table[idx[0][j]];
    run_first += static_cast<std::int64_t>(queued);
    queued = 0;
  };

  V proven_area = zero;
  VF certified_area = zero_f;
  // A circle whose rows and columns all lie inside the image (with a column's slack for the float ends) needs no
  // clamping: a fifth of a row vector's instructions.
  const auto count_rows = [&](auto clip) {
    for (std::int64_t row0 = first; row0 <= last; row0 += static_cast<std::int64_t>(N)) {
      const V rows = hn::Add(hn::Set(d, static_cast<double>(row0)), hn::Iota(d, 0));
      const V dy = hn::Sub(rows, cyv), dy2 = hn::Mul(dy, dy);
      VF disk_lo, disk_end, outer_lo, outer_end;
      if (HWY_LIKELY(
              CertifiedRowSpans(df, dy2, r2v, R2_outer_v, cx_f, tol_f, disk_lo, disk_end, outer_lo, outer_end))) {
        certified_area = hn::Add(certified_area, hn::Sub(disk_end, disk_lo));
      } else {
        V lo, hi;
        const auto to_column = [&](V col) { return hn::DemoteTo(df, hn::Min(hn::Max(col, zero), width)); };
        RowSpans(cc, dy2, r2, lo, hi);
        proven_area = hn::Add(proven_area, hn::Add(hn::Sub(hi, lo), one));
        disk_lo = to_column(lo), disk_end = to_column(hn::Add(hi, one));
        RowSpans(cc, dy2, R2_outer, lo, hi);
        outer_lo = to_column(lo), outer_end = to_column(hn::Add(hi, one));
      }
      VU base;
      VF col_max = width_f;
      if (HWY_LIKELY(row0 >= 0 && row0 + static_cast<std::int64_t>(N) <= cam.height)) {
        base = hn::Add(hn::Set(du, static_cast<std::uint32_t>(class_base + row0 * stride)), row_offsets);
      } else {  // rows outside the image clamp both ends of a span to column 0, so their lookups cancel
        if constexpr (decltype(clip)::value) {
          col_max = hn::DemoteTo(df, hn::IfThenElseZero(hn::And(hn::Ge(rows, zero), hn::Lt(rows, height)), width));
        }
        const V base_d = hn::Add(hn::Mul(hn::Min(hn::Max(rows, zero), last_row), stride_v), class_base_v);
        base = hn::BitCast(du, hn::DemoteTo(hn::Rebind<std::int32_t, D>(), base_d));
      }
      base = hn::Sub(base, magic_bits);
      const auto index = [&](VF col, std::uint32_t* out) {
        if constexpr (decltype(clip)::value) col = hn::Min(hn::Max(col, zero_f), col_max);
        const VU bits = hn::BitCast(du, hn::Add(col, magic));
        hn::Store(hn::Add(base, bits), du, out + queued);
      };
      index(disk_lo, idx[0]);
      index(disk_end, idx[1]);
      index(outer_lo, idx[2]);
      index(outer_end, idx[3]);
      // Lanes past `last` hold empty spans: they are left out of the run, and overwritten by nothing else.
      queued += static_cast<std::size_t>(std::min<std::int64_t>(static_cast<std::int64_t>(N), last - row0 + 1));
      if (queued + N > kRunRows) look_up();
    }
  };
  if (first >= 0 && last < cam.height && cx - reach >= 1 && cx + reach + 2 <= cam.width) {
    count_rows(std::false_type{});
  } else {
    count_rows(std::true_type{});
  }
  look_up();
  DiskCounts counts;
  counts.inside_area =
      static_cast<std::int64_t>(hn::GetLane(hn::SumOfLanes(d, hn::Add(proven_area, hn::PromoteTo(d, certified_area)))));
  counts.inside_class = disk_sum;
  counts.ring_class = static_cast<std::int64_t>(outer_sum) - disk_sum;
  return counts;
}

void EvaluatePoses(const KernelModel& model, const Transform* poses, std::size_t n, double* fitness,
                   SphereTrace* traces) {
  const std::size_t spheres = model.spheres.size();
  BlockCircles circles(spheres);
  std::vector<double> scores(circles.cx.size());  // as the circles, [camera][sphere][pose in block]
  for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
    const std::size_t count = std::min(kBlock, n - b0);
    ProjectBlock(model, poses + b0, count, circles);
    // One (camera, sphere) at a time over the block: its circles are near each other, so their rows share the
    // cache lines of one region of one class table.
    for (int cam = 0; cam < 2; ++cam) {
      for (std::size_t s = 0; s < spheres; ++s) {
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t at = (cam * spheres + s) * kBlock + i;
          SphereTrace* trace = traces ? &traces[((b0 + i) * 2 + cam) * spheres + s] : nullptr;
          scores[at] = 0;
          if (circles.visible[at] == 0) {
            if (trace) *trace = {};
            continue;
          }
          const Circle circle{circles.cx[at], circles.cy[at], circles.r[at]};
          const DiskCounts counts = CountCircle(model.cameras[cam], model.spheres[s].class_index, circle.cx_px,
                                                circle.cy_px, circle.r_px, model.ring_scale);
          scores[at] = sphere_score(counts);
          if (trace) *trace = {true, circle, counts, 0};
        }
      }
    }
    // Summed in the reference's order; an unseen sphere's +0 leaves the sum as the reference's skip does.
    for (std::size_t i = 0; i < count; ++i) {
      double camera_fitness[2];
      for (int cam = 0; cam < 2; ++cam) {
        double sum = 0;
        for (std::size_t s = 0; s < spheres; ++s) sum += scores[(cam * spheres + s) * kBlock + i];
        camera_fitness[cam] = spheres == 0 ? 0.0 : sum / static_cast<double>(spheres);
      }
      fitness[b0 + i] = (camera_fitness[0] + camera_fitness[1]) / 2.0;
    }
  }
}

DiskCounts CountOne(const KernelCamera& camera, int class_index, const Circle& circle, double ring_scale) {
  return CountCircle(camera, class_index, circle.cx_px, circle.cy_px, circle.r_px, ring_scale);
}

const char* TargetName() { return hwy::TargetName(HWY_TARGET); }

}  // namespace HWY_NAMESPACE
}  // namespace simd
}  // namespace dualeye
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace dualeye::simd {

HWY_EXPORT(EvaluatePoses);
HWY_EXPORT(CountOne);
HWY_EXPORT(TargetName);

void evaluate_poses(const KernelModel& model, const Transform* poses, std::size_t n, double* fitness,
                    SphereTrace* traces) {
  if (n == 0) return;
  HWY_DYNAMIC_DISPATCH(EvaluatePoses)(model, poses, n, fitness, traces);
}

DiskCounts count_circle(const KernelCamera& camera, int class_index, const Circle& circle, double ring_scale) {
  return HWY_DYNAMIC_DISPATCH(CountOne)(camera, class_index, circle, ring_scale);
}

const char* dispatched_target() { return HWY_DYNAMIC_DISPATCH(TargetName)(); }

std::vector<const char*> runnable_targets() {
  std::vector<const char*> names;
  for (std::int64_t target : hwy::SupportedAndGeneratedTargets()) names.push_back(hwy::TargetName(target));
  return names;
}

void dispatch_to_for_test(const char* target) {
  std::int64_t mask = 0;
  for (std::int64_t t : hwy::SupportedAndGeneratedTargets()) {
    if (target && std::string_view(target) == hwy::TargetName(t)) mask = t;
  }
  hwy::SetSupportedTargetsForTest(mask);
  hwy::GetChosenTarget().Update(hwy::SupportedTargets());
}

}  // namespace dualeye::simd
#endif
