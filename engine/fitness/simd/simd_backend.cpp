// PLACEHOLDER until the simd helper lands its implementation: delegates to nothing, throws.
#include "engine/fitness/simd/simd_backend.hpp"

#include <stdexcept>

namespace dualeye {
struct SimdBackend::Impl {};
SimdBackend::SimdBackend(const StereoRig&, const Marker&, const FitnessParams&, int) {
  throw std::logic_error("simd backend not built yet");
}
SimdBackend::~SimdBackend() = default;
void SimdBackend::set_frame(const SegmentedImage&, const SegmentedImage&) {}
void SimdBackend::evaluate(std::span<const Transform>, std::span<double>) {}
PoseTraces SimdBackend::trace(std::span<const Transform>) { return {}; }
const char* SimdBackend::target() const { return ""; }
}  // namespace dualeye
