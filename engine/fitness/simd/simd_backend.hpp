// The vectorised CPU fitness (Google Highway, dynamic dispatch): the reference's arithmetic in double, lanes
// across poses for the projection and across rows for the spans, spread over threads for large populations.
#pragma once

#include <memory>

#include "engine/fitness/backend.hpp"

namespace dualeye {

class SimdBackend final : public FitnessBackend {
 public:
  // threads: workers for large populations; 0: one per hardware thread.
  SimdBackend(const StereoRig& rig, const Marker& marker, const FitnessParams& params, int threads = 0);
  ~SimdBackend() override;
  const char* name() const override { return "simd"; }
  void set_frame(const SegmentedImage& left, const SegmentedImage& right) override;
  void evaluate(std::span<const Transform> T_cam_marker, std::span<double> fitness) override;
  // What evaluate computes, per (pose, camera, sphere); see SphereTrace.
  PoseTraces trace(std::span<const Transform> T_cam_marker);
  // The instruction set Highway dispatched to on this machine ("AVX3", "AVX2", "NEON", ...).
  const char* target() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dualeye
