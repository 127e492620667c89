// Selection, step 2, one workgroup: the threshold bin t, the largest with #{bin >= t} >= elites, and
// #{bin > t}, into selection[0], selection[1]. Then the histogram is zeroed for the next generation.
#version 450
#extension GL_GOOGLE_include_directive : require
#include "evolve_common.glsl"

layout(local_size_x = 256) in;
layout(std430, binding = 0) buffer Histogram { uint histogram[]; };
layout(std430, binding = 1) writeonly buffer Selection { uint selection[]; };

shared uint above_chunk[257];  // above_chunk[c]: genes in bins >= 16 c (above_chunk[256] = 0)

void main() {
  uint t = gl_LocalInvocationID.x;
  uint counts[16];
  uint sum = 0u;
  for (uint k = 0u; k < 16u; ++k) {
    counts[k] = histogram[16u * t + k];
    sum += counts[k];
  }
  above_chunk[t] = sum;
  if (t == 0u) above_chunk[256] = 0u;
  barrier();
  // Suffix sums over the 256 chunks (Hillis-Steele, descending).
  for (uint step = 1u; step < 256u; step <<= 1) {
    uint add = t + step < 256u ? above_chunk[t + step] : 0u;
    barrier();
    above_chunk[t] += add;
    barrier();
  }
  // Exactly one chunk holds the threshold: enough genes from it upward, too few from the next.
  if (above_chunk[t] >= pc.elites && above_chunk[t + 1u] < pc.elites) {
    uint above = above_chunk[t + 1u];
    uint k = 15u;
    while (above + counts[k] < pc.elites) above += counts[k--];
    selection[0] = 16u * t + k;
    selection[1] = above;
  }
  for (uint k = 0u; k < 16u; ++k) histogram[16u * t + k] = 0u;
}
