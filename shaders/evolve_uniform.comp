// Genes first .. population-1 drawn uniformly (cold start, or the tail redrawn after a lost marker).
#version 450
#extension GL_GOOGLE_include_directive : require
#include "counter_rng.glsl"
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) writeonly buffer Genes { uint genes[]; };

void main() {
  uint i = pc.first + gl_GlobalInvocationID.x;
  if (i >= pc.population) return;
  uint stream = gene_stream(stream_key(pc.seed, pc.frame, 0u), i);
  uint f[6];
  for (uint k = 0u; k < 6u; ++k) f[k] = draw_from(stream, k) >> (32u - pc.bits);
  genes[3u * i] = f[0] | (f[1] << 16);
  genes[3u * i + 1u] = f[2] | (f[3] << 16);
  genes[3u * i + 2u] = f[4] | (f[5] << 16);
}
