// Selection, step 4: the elites, in index order, into slots 0..elites-1 of the next population with their
// fitness. Gene i's slot is #{above before i} + min(#{ties before i}, elites - #{above}), from the block
// counts of the blocks before this one and a prefix sum inside it: deterministic, no atomics in the output.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Genes { uint genes[]; };
layout(std430, binding = 1) readonly buffer Fitness { float fitness[]; };
layout(std430, binding = 2) readonly buffer Selection { uint selection[]; };
layout(std430, binding = 3) readonly buffer BlockCounts { uint block_counts[]; };
layout(std430, binding = 4) writeonly buffer NextGenes { uint next_genes[]; };
layout(std430, binding = 5) writeonly buffer NextFitness { float next_fitness[]; };

shared uint block_above, block_ties;
shared uint scan_above[256], scan_ties[256];

void main() {
  uint t = gl_LocalInvocationID.x, block = gl_WorkGroupID.x;
  if (t == 0u) block_above = block_ties = 0u;
  barrier();
  uint before_above = 0u, before_ties = 0u;
  for (uint b = t; b < block; b += 256u) {
    before_above += block_counts[2u * b];
    before_ties += block_counts[2u * b + 1u];
  }
  atomicAdd(block_above, before_above);
  atomicAdd(block_ties, before_ties);

  uint threshold = selection[0], take = pc.elites - selection[1];
  uint first = block * kBlock + t * 4u, last = min(first + 4u, pc.population);
  uint bins[4];
  uint mine_above = 0u, mine_ties = 0u;
  for (uint i = first; i < last; ++i) {
    bins[i - first] = fitness_bin(fitness[i]);
    mine_above += bins[i - first] > threshold ? 1u : 0u;
    mine_ties += bins[i - first] == threshold ? 1u : 0u;
  }
  scan_above[t] = mine_above;
  scan_ties[t] = mine_ties;
  barrier();
  for (uint step = 1u; step < 256u; step <<= 1) {  // inclusive prefix sums (Hillis-Steele)
    uint add_above = t >= step ? scan_above[t - step] : 0u, add_ties = t >= step ? scan_ties[t - step] : 0u;
    barrier();
    scan_above[t] += add_above;
    scan_ties[t] += add_ties;
    barrier();
  }
  uint above = block_above + scan_above[t] - mine_above, ties = block_ties + scan_ties[t] - mine_ties;
  for (uint i = first; i < last; ++i) {
    uint bin = bins[i - first];
    if (bin > threshold || (bin == threshold && ties < take)) {
      uint slot = above + min(ties, take);
      next_genes[3u * slot] = genes[3u * i];
      next_genes[3u * slot + 1u] = genes[3u * i + 1u];
      next_genes[3u * slot + 2u] = genes[3u * i + 2u];
      next_fitness[slot] = fitness[i];
    }
    above += bin > threshold ? 1u : 0u;
    ties += bin == threshold ? 1u : 0u;
  }
}
