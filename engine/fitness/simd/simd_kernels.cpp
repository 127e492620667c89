// The simd backend's kernels, compiled once per instruction set (Highway's foreach_target re-includes this file,
// and with it the -inl.h files, once per target) and picked at run time. Every double operation repeats the scalar
// reference's, in its order (the engine is built without FMA contraction), so circles, counts and fitness come out
// bit-identical: lanes run across poses for the projection (projection-inl.h) and across rows for the spans
// (row_spans-inl.h, circle_count-inl.h).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "engine/fitness/simd/simd_kernels.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
#include "hwy/highway.h"

#include <algorithm>
#include <string_view>
#include <vector>

#include "engine/fitness/simd/circle_count-inl.h"
#include "engine/fitness/simd/projection-inl.h"
#include "engine/fitness/simd/simd_kernels.hpp"

HWY_BEFORE_NAMESPACE();
namespace dualeye {
namespace simd {
namespace HWY_NAMESPACE {

// The scores of one block's circles, one (camera, sphere) at a time over the block: its circles are near each
// other, so their rows share the cache lines of one region of one class table. N circles at a time are counted in
// parts; those the parts cannot count are counted row by row.
void ScoreBlock(const KernelModel& model, const BlockCircles& circles, std::size_t count, std::vector<double>& scores,
                SphereTrace* traces) {
  const D d;
  const std::size_t N = hn::Lanes(d), spheres = model.spheres.size();
  for (int cam = 0; cam < 2; ++cam) {
    const KernelCamera& camera = model.cameras[cam];
    for (std::size_t s = 0; s < spheres; ++s) {
      const int class_index = model.spheres[s].class_index;
      for (std::size_t i0 = 0; i0 < count; i0 += N) {
        const std::size_t at0 = (cam * spheres + s) * kBlock + i0;
        V cx = hn::LoadU(d, &circles.cx[at0]), cy = hn::LoadU(d, &circles.cy[at0]), r = hn::LoadU(d, &circles.r[at0]);
        const M visible = hn::And(hn::Ne(hn::LoadU(d, &circles.visible[at0]), hn::Zero(d)),
                                  hn::FirstN(d, count - i0));
        V r_outer2, reach;
        M has_ring;
        const M parts = hn::And(visible, PartsLanes(camera, cx, cy, r, model.ring_scale, r_outer2, reach, has_ring));
        DiskCounts counts[kMaxLanes];
        if (!hn::AllFalse(d, parts)) {
          // The other lanes take the first counted lane's circle, so that they walk no further than it.
          const std::size_t first = static_cast<std::size_t>(hn::FindFirstTrue(d, parts));
          const auto lane = [&](V v) { return hn::IfThenElse(parts, v, hn::Set(d, hn::ExtractLane(v, first))); };
          cx = lane(cx), cy = lane(cy), r = lane(r), r_outer2 = lane(r_outer2), reach = lane(reach);
          has_ring = hn::Ne(lane(hn::IfThenElseZero(has_ring, hn::Set(d, 1.0))), hn::Zero(d));
          CountByParts(camera, class_index, cx, cy, r, r_outer2, reach, has_ring, counts);
        }
        alignas(64) double in_parts[kMaxLanes], seen[kMaxLanes];
        hn::Store(hn::IfThenElseZero(parts, hn::Set(d, 1.0)), d, in_parts);
        hn::Store(hn::IfThenElseZero(visible, hn::Set(d, 1.0)), d, seen);
        for (std::size_t j = 0; j < N && i0 + j < count; ++j) {
          const std::size_t at = at0 + j, i = i0 + j;
          SphereTrace* trace = traces ? &traces[(i * 2 + cam) * spheres + s] : nullptr;
          scores[at] = 0;
          if (seen[j] == 0) {
            if (trace) *trace = {};
            continue;
          }
          const Circle circle{circles.cx[at], circles.cy[at], circles.r[at]};
          if (in_parts[j] == 0) {
            counts[j] = CountCircleRows(camera, class_index, circle.cx_px, circle.cy_px, circle.r_px, model.ring_scale);
          }
          scores[at] = model.definition.sphere_term(counts[j]);
          if (trace) *trace = {true, circle, counts[j], 0};
        }
      }
    }
  }
}

void EvaluatePoses(const KernelModel& model, const Transform* poses, std::size_t n, double* fitness,
                   SphereTrace* traces) {
  const std::size_t spheres = model.spheres.size();
  BlockCircles circles(spheres);
  std::vector<double> scores(circles.cx.size());  // as the circles, [camera][sphere][pose in block]
  for (std::size_t b0 = 0; b0 < n; b0 += kBlock) {
    const std::size_t count = std::min(kBlock, n - b0);
    ProjectBlock(model, poses + b0, count, circles);
    ScoreBlock(model, circles, count, scores, traces ? traces + b0 * 2 * spheres : nullptr);
    // Summed in the reference's order; an unseen sphere's +0 leaves the sum as the reference's skip does.
    for (std::size_t i = 0; i < count; ++i) {
      double camera_fitness[2];
      for (int cam = 0; cam < 2; ++cam) {
        double sum = 0;
        for (std::size_t s = 0; s < spheres; ++s) sum += scores[(cam * spheres + s) * kBlock + i];
        camera_fitness[cam] = model.definition.camera_fitness(cam, sum, spheres);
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

namespace {

// Every compiled target's kernels, reached by name rather than through Highway's dispatch, so that a test can run
// each one: Highway 1.0.3's SetSupportedTargetsForTest does not reach every target (on an AVX2 machine SCALAR and
// SSE4 stay on AVX2), and the scalar target's spans are certified by code of their own.
struct TargetKernels {
  std::int64_t target;
  decltype(&HWY_STATIC_DISPATCH(EvaluatePoses)) evaluate;
  decltype(&HWY_STATIC_DISPATCH(CountOne)) count;
};

#define DUALEYE_TARGET_KERNELS(T) TargetKernels{HWY_##T, &N_##T::EvaluatePoses, &N_##T::CountOne},
constexpr TargetKernels kCompiled[] = {
#if HWY_TARGETS & HWY_AVX3_DL
    DUALEYE_TARGET_KERNELS(AVX3_DL)
#endif
#if HWY_TARGETS & HWY_AVX3
    DUALEYE_TARGET_KERNELS(AVX3)
#endif
#if HWY_TARGETS & HWY_AVX2
    DUALEYE_TARGET_KERNELS(AVX2)
#endif
#if HWY_TARGETS & HWY_SSE4
    DUALEYE_TARGET_KERNELS(SSE4)
#endif
#if HWY_TARGETS & HWY_SSSE3
    DUALEYE_TARGET_KERNELS(SSSE3)
#endif
#if HWY_TARGETS & HWY_SVE2_128
    DUALEYE_TARGET_KERNELS(SVE2_128)
#endif
#if HWY_TARGETS & HWY_SVE_256
    DUALEYE_TARGET_KERNELS(SVE_256)
#endif
#if HWY_TARGETS & HWY_SVE2
    DUALEYE_TARGET_KERNELS(SVE2)
#endif
#if HWY_TARGETS & HWY_SVE
    DUALEYE_TARGET_KERNELS(SVE)
#endif
#if HWY_TARGETS & HWY_NEON
    DUALEYE_TARGET_KERNELS(NEON)
#endif
#if HWY_TARGETS & HWY_EMU128
    DUALEYE_TARGET_KERNELS(EMU128)
#endif
#if HWY_TARGETS & HWY_SCALAR
    DUALEYE_TARGET_KERNELS(SCALAR)
#endif
};
#undef DUALEYE_TARGET_KERNELS

// The target dispatch_to_for_test chose, or null: Highway's run-time choice.
const TargetKernels* g_forced = nullptr;

bool runs_here(std::int64_t target) {
  return target == HWY_SCALAR || target == HWY_EMU128 || (hwy::SupportedTargets() & target) != 0;
}

}  // namespace

void evaluate_poses(const KernelModel& model, const Transform* poses, std::size_t n, double* fitness,
                    SphereTrace* traces) {
  if (n == 0) return;
  if (g_forced) return g_forced->evaluate(model, poses, n, fitness, traces);
  HWY_DYNAMIC_DISPATCH(EvaluatePoses)(model, poses, n, fitness, traces);
}

DiskCounts count_circle(const KernelCamera& camera, int class_index, const Circle& circle, double ring_scale) {
  if (g_forced) return g_forced->count(camera, class_index, circle, ring_scale);
  return HWY_DYNAMIC_DISPATCH(CountOne)(camera, class_index, circle, ring_scale);
}

const char* dispatched_target() {
  return g_forced ? hwy::TargetName(g_forced->target) : HWY_DYNAMIC_DISPATCH(TargetName)();
}

std::vector<const char*> runnable_targets() {
  std::vector<const char*> names;
  for (const TargetKernels& k : kCompiled)
    if (runs_here(k.target)) names.push_back(hwy::TargetName(k.target));
  return names;
}

void dispatch_to_for_test(const char* target) {
  g_forced = nullptr;
  for (const TargetKernels& k : kCompiled)
    if (target && runs_here(k.target) && std::string_view(target) == hwy::TargetName(k.target)) g_forced = &k;
}

}  // namespace dualeye::simd
#endif
