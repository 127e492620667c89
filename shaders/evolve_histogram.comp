// Selection, step 1: the 4096-bin histogram of the population's fitness bins. Counts are sums, so the
// atomics' order cannot show in the result. A workgroup counts 4096 genes in shared memory and adds only its
// non-empty bins to the global histogram: a converged population fills few bins, so few global atomics.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Fitness { float fitness[]; };
layout(std430, binding = 1) buffer Histogram { uint histogram[]; };

shared uint local_bins[kBins];

void main() {
  uint t = gl_LocalInvocationID.x;
  for (uint b = t; b < kBins; b += 256u) local_bins[b] = 0u;
  barrier();
  uint first = gl_WorkGroupID.x * 4096u;
  for (uint i = first + t; i < min(first + 4096u, pc.population); i += 256u) atomicAdd(local_bins[fitness_bin(fitness[i])], 1u);
  barrier();
  for (uint b = t; b < kBins; b += 256u)
    if (local_bins[b] != 0u) atomicAdd(histogram[b], local_bins[b]);
}
