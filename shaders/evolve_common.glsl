// What the evolve_*.comp kernels share: the push constants of engine/vulkan/device_evolution.cpp (EvolvePush)
// and the gene layout on the device, three words per gene, word w = field 2w | field 2w+1 << 16.
#ifndef DUALEYE_EVOLVE_COMMON_GLSL
#define DUALEYE_EVOLVE_COMMON_GLSL

layout(push_constant) uniform EvolvePush {
  uint population;
  uint elites;
  uint bits;
  uint mutation_threshold;
  uint seed;
  uint frame;
  uint generation;
  uint first;  // evolve_uniform: first gene redrawn
} pc;

const uint kBins = 4096u;
const uint kBlock = 1024u;  // genes per workgroup of evolve_count and evolve_compact (256 threads x 4)

// wide::fitness_bin: clamp (NaN fails >= and becomes -1), then an exact power-of-two scaling and floor.
uint fitness_bin(float fitness) {
  float f = fitness >= -1.0 ? min(fitness, 1.0) : -1.0;
  int bin = int(floor(f * 2048.0)) + 2048;
  return uint(clamp(bin, 0, int(kBins) - 1));
}

#endif
