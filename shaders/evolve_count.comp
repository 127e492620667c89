// Selection, step 3: per block of 1024 genes, how many lie above the threshold bin and how many on it
// (block_counts[2b], block_counts[2b + 1]), for the prefix sums of evolve_compact.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Fitness { float fitness[]; };
layout(std430, binding = 1) readonly buffer Selection { uint selection[]; };
layout(std430, binding = 2) writeonly buffer BlockCounts { uint block_counts[]; };

shared uint above, ties;

void main() {
  if (gl_LocalInvocationID.x == 0u) above = ties = 0u;
  barrier();
  uint threshold = selection[0];
  uint mine_above = 0u, mine_ties = 0u;
  uint first = gl_WorkGroupID.x * kBlock + gl_LocalInvocationID.x * 4u;
  for (uint i = first; i < min(first + 4u, pc.population); ++i) {
    uint bin = fitness_bin(fitness[i]);
    mine_above += bin > threshold ? 1u : 0u;
    mine_ties += bin == threshold ? 1u : 0u;
  }
  atomicAdd(above, mine_above);
  atomicAdd(ties, mine_ties);
  barrier();
  if (gl_LocalInvocationID.x == 0u) {
    block_counts[2u * gl_WorkGroupID.x] = above;
    block_counts[2u * gl_WorkGroupID.x + 1u] = ties;
  }
}
