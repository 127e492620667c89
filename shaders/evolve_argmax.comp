// The best gene, one workgroup: argmax fitness, ties to the lowest index. result = index, fitness bits, the
// gene's three words.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) readonly buffer Genes { uint genes[]; };
layout(std430, binding = 1) readonly buffer Fitness { float fitness[]; };
layout(std430, binding = 2) writeonly buffer Result { uint result[]; };

shared float best_fitness[256];
shared uint best_index[256];

bool better(float f, uint i, float g, uint k) { return f > g || (f == g && i < k); }

void main() {
  uint t = gl_LocalInvocationID.x;
  float f = uintBitsToFloat(0xff800000u);  // -inf: a thread past the population loses every comparison
  uint index = 0xffffffffu;
  for (uint i = t; i < pc.population; i += 256u) {
    if (fitness[i] > f) {  // strided upward, so a tie keeps the lower index already held
      f = fitness[i];
      index = i;
    }
  }
  best_fitness[t] = f;
  best_index[t] = index;
  barrier();
  for (uint half_size = 128u; half_size > 0u; half_size >>= 1) {
    if (t < half_size && better(best_fitness[t + half_size], best_index[t + half_size], best_fitness[t], best_index[t])) {
      best_fitness[t] = best_fitness[t + half_size];
      best_index[t] = best_index[t + half_size];
    }
    barrier();
  }
  if (t == 0u) {
    uint i = best_index[0];
    result[0] = i;
    result[1] = floatBitsToUint(best_fitness[0]);
    result[2] = genes[3u * i];
    result[3] = genes[3u * i + 1u];
    result[4] = genes[3u * i + 2u];
  }
}
