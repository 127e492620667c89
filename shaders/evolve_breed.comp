// One child per invocation into slots elites..population-1, bred from the elites in slots 0..elites-1 of the
// same buffer: two-point crossover over the field-major, MSB-first bit string, then per-bit mutation, every
// choice drawn from the counter RNG exactly as wide::breed does.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "counter_rng.glsl"
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) buffer Genes { uint genes[]; };

void main() {
  uint j = pc.elites + gl_GlobalInvocationID.x;
  if (j >= pc.population) return;
  uint stream = gene_stream(stream_key(pc.seed, pc.frame, pc.generation), j);
  uint a = draw_from(stream, 0u) % pc.elites, b = draw_from(stream, 1u) % pc.elites;
  uint length = 6u * pc.bits;
  uint c0 = draw_from(stream, 2u) % (length + 1u), c1 = draw_from(stream, 3u) % (length + 1u);
  uint lo = min(c0, c1), hi = max(c0, c1);
  uint child[3] = uint[3](0u, 0u, 0u);
  for (uint f = 0u; f < 6u; ++f) {
    uint word = f >> 1, shift = (f & 1u) * 16u;
    uint from_a = (genes[3u * a + word] >> shift) & 0xffffu, from_b = (genes[3u * b + word] >> shift) & 0xffffu;
    uint mask_b = 0u, flips = 0u;
    for (uint k = 0u; k < pc.bits; ++k) {
      uint i = f * pc.bits + k, mask = 1u << (pc.bits - 1u - k);
      if (i >= lo && i < hi) mask_b |= mask;
      if (draw_from(stream, 4u + i) < pc.mutation_threshold) flips |= mask;
    }
    child[word] |= (((from_a & ~mask_b) | (from_b & mask_b)) ^ flips) << shift;
  }
  genes[3u * j] = child[0];
  genes[3u * j + 1u] = child[1];
  genes[3u * j + 2u] = child[2];
}
