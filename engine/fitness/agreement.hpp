// How far each backend's fitness may lie from the scalar reference's on the same pose. The equivalence tests
// and `dualeye bench` use these numbers; docs/performance.md explains them.
#pragma once

#include <string>

namespace dualeye {

// simd does the reference's double arithmetic in the same order: identical. vulkan projects in float, so a
// lattice point within float rounding of a disk or ring edge may land on the other side: one pixel of a sphere
// of area A moves that camera's fitness by 1/(3A) and the pose's by half that; 2e-3 allows a few such pixels on
// the smallest spheres the tracker sees (A >= 300 px).
inline double agreement_tolerance(const std::string& backend) {
  if (backend == "vulkan") return 2e-3;
  return 0.0;
}

}  // namespace dualeye
