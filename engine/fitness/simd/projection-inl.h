// Projection of a block of poses to circles, lanes across poses: every double operation repeats the scalar
// reference's (Transform, CameraModel::distort_to_pixel, project_sphere) in its order, so the circles come out
// bit-identical. Re-included once per Highway target through simd_kernels.cpp's foreach_target.
#if defined(DUALEYE_SIMD_PROJECTION_INL_H_) == defined(HWY_TARGET_TOGGLE)  // NOLINT
#ifdef DUALEYE_SIMD_PROJECTION_INL_H_
#undef DUALEYE_SIMD_PROJECTION_INL_H_
#else
#define DUALEYE_SIMD_PROJECTION_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <vector>

#include "engine/fitness/simd/lanes-inl.h"
#include "engine/fitness/simd/simd_kernels.hpp"
#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace dualeye::simd::HWY_NAMESPACE {

// Poses are projected this many at a time; a multiple of every target's lane count.
constexpr std::size_t kBlock = 64;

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
  explicit BlockCircles(std::size_t spheres)
      : cx(2 * spheres * kBlock), cy(cx.size()), r(cx.size()), visible(cx.size()) {}
  std::vector<double> cx, cy, r, visible;
};

// The poses of a block as structure of arrays (x, y, z, w of the rotation, then the translation), so that lanes
// load N poses' components at once; padding lanes repeat the last pose.
struct BlockPoses {
  alignas(64) double component[7][kBlock];
};

HWY_INLINE void Transpose(const Transform* poses, std::size_t n, BlockPoses& out) {
  for (std::size_t i = 0; i < kBlock; ++i) {
    const Transform& T = poses[std::min(i, n - 1)];
    out.component[0][i] = T.rotation.x(), out.component[1][i] = T.rotation.y();
    out.component[2][i] = T.rotation.z(), out.component[3][i] = T.rotation.w();
    out.component[4][i] = T.translation_mm.x(), out.component[5][i] = T.translation_mm.y();
    out.component[6][i] = T.translation_mm.z();
  }
}

// The circles of poses[0, n), n <= kBlock, in both cameras (the right one through T_right_left).
void ProjectBlock(const KernelModel& model, const Transform* poses, std::size_t n, BlockCircles& out) {
  const D d;
  const std::size_t N = hn::Lanes(d);
  BlockPoses soa;
  Transpose(poses, n, soa);
  const auto c = [&](double value) { return hn::Set(d, value); };
  const auto load = [&](int component, std::size_t i) { return hn::Load(d, soa.component[component] + i); };
  const V3 q_rl{c(model.right_left_q[0]), c(model.right_left_q[1]), c(model.right_left_q[2])};
  const V w_rl = c(model.right_left_q[3]);
  const V3 t_rl{c(model.right_left_t[0]), c(model.right_left_t[1]), c(model.right_left_t[2])};
  const std::size_t spheres = model.spheres.size();
  const std::size_t padded = (n + N - 1) / N * N;
  for (std::size_t i = 0; i < padded; i += N) {
    const V3 q{load(0, i), load(1, i), load(2, i)};
    const V w = load(3, i);
    const V3 t{load(4, i), load(5, i), load(6, i)};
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

}  // namespace dualeye::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
