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
// other, so their rows share the cache lines of one region of one class table.
void ScoreBlock(const KernelModel& model, const BlockCircles& circles, std::size_t count, std::vector<double>& scores,
                SphereTrace* traces) {
  const std::size_t spheres = model.spheres.size();
  for (int cam = 0; cam < 2; ++cam) {
    for (std::size_t s = 0; s < spheres; ++s) {
      for (std::size_t i = 0; i < count; ++i) {
        const std::size_t at = (cam * spheres + s) * kBlock + i;
        SphereTrace* trace = traces ? &traces[(i * 2 + cam) * spheres + s] : nullptr;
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
