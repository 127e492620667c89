// The lane types every simd kernel file works in, one set per Highway target. Included once per target by the
// files that simd_kernels.cpp re-includes through foreach_target, hence the toggling guard instead of #pragma once.
#if defined(DUALEYE_SIMD_LANES_INL_H_) == defined(HWY_TARGET_TOGGLE)  // NOLINT
#ifdef DUALEYE_SIMD_LANES_INL_H_
#undef DUALEYE_SIMD_LANES_INL_H_
#else
#define DUALEYE_SIMD_LANES_INL_H_
#endif

#include <cstdint>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace dualeye::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using D = hn::ScalableTag<double>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;
// Floats and 32-bit indices of the same lane count as D: span ends and table indices.
using DF = hn::Rebind<float, D>;
using VF = hn::Vec<DF>;
using DU = hn::Rebind<std::uint32_t, D>;
using VU = hn::Vec<DU>;

}  // namespace dualeye::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif
